% =============================================================================
% world.lp -- grounding the instruction in the world, and Algorithm 1.
%
% Facts from the driver (tcar_asp/logic/facts.py), all words lower-cased strings:
%   task(K)                      K-th task of the instruction (0-based, spoken order)
%   reading(K, Frame, W)         a frame reading of task K with weight W (permille)
%   lu(K, "words"), lu_word(K, "w")    the lexical unit
%   words(K, Role, Src, "text")  an argument's words; Src = instruction | dialogue
%   head(K, Role, Src, "w")      its semantic head (and the head's lemma)
%   ngram(K, Role, Src, "w..", N, H)  its N-word n-grams, H=1 if they contain the head
%   lemma_gram(K, Role, Src, "w..")   an n-gram of its lemmas that its words as said do not have
%   confidence(K, Role, W)       the argument's confidence (permille)
%   arg_at(K, Role, P)           the token position where an argument said in the instruction starts
%   lu_at(K, P, Q)               the lexical unit's tokens P..Q-1
%   said(P, N, "w..")            the instruction's N-word n-grams (words and lemmas) from token P
%   attribute(K, Role, Src, "w") an adjective or noun said before the argument's head ("green" of "the green mug")
%   predicated(K, Role, Src, "w", "w..")  an adjective or participle said last, right after a noun, and the words
%                                before it ("cold" and "the milk" of "the milk cold")
%   one_gram(K, Role, Src, "w..", N)  an argument's n-grams over a one-word read as the noun it stands for
%                                ("the blue one" after "the red mug": "blue mug"; said/3 has them too)
%   numeral("12", 12)            a word of digits said, and its value
%   conditioned(P, Q)            the task said from token P is the condition of the one said from Q ("switch off
%                                the lamp if it is on": report.lp unmet/1)
%   stated(P)                    the task said from token P is said as a statement, not asked ("bring me my aspirin it
%                                is in the drawer": report.lp asked_later/1)
%   was_at(O, H)                 the thing O was at H before the conversation's last plan moved it ("put it back")
%   done_before(K)               an earlier stage of the driver's solve planned task K (report.lp asked_later/1)
%   cut(K, Role, X, Next, B)     Role's words might end at token X, not B (Next: the role said right after, or "");
%                                the words before X are Role's from source cut(Role, X), those after role after's
%   region_phrase(K, Role, S, "marker", "head")   a phrase from token S after Role's head
%   phrase_part(K, Role, S, "marker", "head")     a phrase inside it
%   hint_ref(K, Role, E), hint_frame(K, Frame)   what the dialogue settled
%   earlier(E, R)                what the conversation's instruction before was about, R = 0 the latest
%   option(world_context), option(coreference)   the configuration
% World facts: kb/fluents/*.rq (isa, label, name, in_room, connected, person_at, init(F)).
% =============================================================================

#program base.

% ---- readings and the frame element filling each slot ----
rd(K, F) :- reading(K, F, _).
rd(K, F) :- hint_frame(K, F), task(K).
rd(K, F) :- implied(K, F, _).
known(F) :- frame_kind(F, _).
slot(F, S) :- slot_role(F, S, _, _).

has_src(K, Role, Src) :- words(K, Role, Src, _).
% use(K, Role, Src, Words): Role's words are those given for Words from Src (Words = Role, except the
% words after a cut, below)
use(K, Role, dialogue, Role)    :- has_src(K, Role, dialogue).
use(K, Role, instruction, Role) :- has_src(K, Role, instruction), not has_src(K, Role, dialogue),
                                   not recut_role(K, Role).
use(K, Role, Src) :- use(K, Role, Src, _).
has_role(K, Role) :- use(K, Role, _).
has_role(K, Role) :- hint_ref(K, Role, _).

% ---- where a thing's words end: the world decides (templates.lp recut/3) ----
% The parser may end a theme's words too late ("take the glass near the book": the glass is not
% there, so it is brought there) or too early ("take the glass | near the book": it is there, so it
% is taken).  Each phrase said after the theme's head (region_phrase/5) is tested against the world:
% true when something the head names is at or beside what the phrase names, never for a goal marker
% ("to the kitchen").  The theme's words end at the first phrase that is not true (and no true one
% follows), and the rest says where it goes; when none is left, they take in the words the parser
% gave as that goal.
% A phrase naming nothing the world knows is neither.  cut/4 gives every cut but the parser's own.
cuttable(K, R1, R2) :- recut(F, R1, R2), top_reading(K, F), has_src(K, R1, instruction),
                       not has_src(K, R1, dialogue), option(world_context).
top_reading(K, F) :- reading(K, F, W), W = #max { W2 : reading(K, _, W2) }.
theme_cand(K, R1, E) :- cuttable(K, R1, _), head(K, R1, instruction, W), label(E, W), isa(E, object).
% ... or a word for a class of them ("bring me everything on the coffee table": language.lp class_word/2)
theme_cand(K, R1, E) :- cuttable(K, R1, _), head(K, R1, instruction, W), class_word(W, C), isa(E, C),
                        isa(E, object).
phrase_names(K, R1, S, H) :- region_phrase(K, R1, S, M, W), place_marker(M), cuttable(K, R1, _), label(H, W).
% ... and a place named inside it ("near the bottle on the desk": the desk), not a room (things share rooms)
part_names(K, R1, S, H) :- phrase_part(K, R1, S, M, W), place_marker(M), tested(K, R1, S), label(H, W),
                           not isa(H, room).
beside(E, H) :- theme_cand(_, _, E), located(E, H).
beside(E, H) :- theme_cand(_, _, E), init(hasobject(P, E)), init(hasobject(P, H)), E != H.
% only a phrase that says where something is ("on", "near": language.lp place_marker/1) is tested
tested(K, R1, S) :- phrase_names(K, R1, S, _).
phrase_true(K, R1, S) :- phrase_names(K, R1, S, H), theme_cand(K, R1, E), beside(E, H).
phrase_true(K, R1, S) :- part_names(K, R1, S, H), theme_cand(K, R1, E), beside(E, H).
phrase_false(K, R1, S) :- region_phrase(K, R1, S, M, _), cuttable(K, R1, _), goal_marker(M).
phrase_false(K, R1, S) :- tested(K, R1, S), theme_cand(K, R1, _), not phrase_true(K, R1, S).
% ... and one led by the words of the element its words may end in (templates.lp lead_role/3)
phrase_false(K, R1, S) :- region_phrase(K, R1, S, M, _), cuttable(K, R1, R2), top_reading(K, F),
                          lead_role(F, M, R2).
% what follows a goal never says where the thing is ("take the phone near the tv on the table", the tv
% being nowhere near the table: still the phone on the table): a phrase not true is the goal's start only
% when no phrase after it names the very place the thing is on or beside (a room it shares with the goal
% is no such evidence: "bring the book on the table in the kitchen"), or when it says where things go ("to")
goal_start(K, R1, S) :- phrase_false(K, R1, S), not true_after(K, R1, S), not carried_on(K).
goal_start(K, R1, S) :- phrase_false(K, R1, S), region_phrase(K, R1, S, M, _), goal_marker(M).
true_after(K, R1, S) :- phrase_false(K, R1, S), phrase_names(K, R1, S2, H), S2 > S, not isa(H, room),
                        theme_cand(K, R1, E), beside(E, H).
% ... nor when the next task takes the thing on ("take the mug in the kitchen and bring it to the
% bathtub": "it" is its theme, and it says where the thing goes, templates.lp destination/2): the
% phrase then only says, wrongly, where the thing is (Algorithm 1 tells the speaker), not where it
% should go first
carried_on(K) :- cuttable(K, _, _), task(K + 1), reading(K + 1, F, _), slot_role(F, theme, T, _),
                 head(K + 1, T, instruction, W), pronoun(W, thing), destination(F, S), slot_role(F, S, G, _),
                 has_src(K + 1, G, instruction).
first_false(K, R1, X) :- goal_start(K, R1, _), X = #min { S : goal_start(K, R1, S) }.
cut_ok(K, R1, X) :- cut(K, R1, X, "", _), cuttable(K, R1, _).
cut_ok(K, R1, X) :- cut(K, R1, X, R2, _), cuttable(K, R1, R2).
% ... or one no slot of the reading takes, its words then the goal's too ("give [the book to the person] [in the
% kitchen]", the parser's Reason: the recipient is the person in the kitchen)
cut_ok(K, R1, X) :- cut(K, R1, X, R2, _), R2 != "", cuttable(K, R1, _), top_reading(K, F), not takes_role(F, R2).
cut_at(K, R1, X) :- first_false(K, R1, X), cut_ok(K, R1, X), not goal_led(K, R1, X).
% (not past words of the next role that start with a word saying where things go: "bring the newspaper [to alice in
% the kitchen]", spaCy's "to alice" no phrase of its own, had given the theme "the newspaper to alice")
goal_led(K, R1, X) :- cut(K, R1, X, R2, B), R2 != "", X > B, said(B, 1, M), goal_marker(M).
% the parser's goal taken into the theme: only when its first phrase is true, and when the task has a
% reading that takes the theme but has no slot for that goal ("take": Taking)
cut_at(K, R1, X) :- cut_ok(K, R1, X), not first_false(K, R1, _), not has_src(K, after, cut(R1, X)),
                    not goal_led(K, R1, X), cut(K, R1, X, R2, B), R2 != "", phrase_true(K, R1, B),
                    merge_reading(K, R1, R2).
merge_reading(K, R1, R2) :- cuttable(K, R1, R2), reading(K, F, _), recut(F, R1, R2), not takes_role(F, R2).
% ... or whose slot for that goal another element the person said fills first ("bring me the mug on the
% coffee table": "me" is where it goes, so "on the coffee table" says which mug)
merge_reading(K, R1, R2) :- cuttable(K, R1, R2), reading(K, F, _), recut(F, R1, R2), slot_role(F, S, R2, P),
                            slot_role(F, S, R3, P3), P3 < P, has_src(K, R3, instruction).
takes_role(F, Role) :- slot_role(F, _, Role, _).
recut_role(K, R1) :- cut_at(K, R1, _).
recut_role(K, R2) :- cut_at(K, R1, X), cut(K, R1, X, R2, _), R2 != "".
use(K, R1, cut(R1, X), R1) :- cut_at(K, R1, X).
use(K, R2, cut(R1, X), after) :- cut_at(K, R1, X), cuttable(K, R1, R2), has_src(K, after, cut(R1, X)),
                                 not has_src(K, R2, dialogue).
% a noun compound the parser cut in two ("open [the bathroom] [door]": spaCy's parse hangs "door" apart, and the
% extractor makes it a second element): the next element's words are the first's when some individual's
% name starts in the first and ends with the next, and that individual suits a slot the first fills
% (what the words name, not a thing and its place: "the bathroom door" is no door in a bathroom)
compound_cut(K, R1, X) :- cut(K, R1, X, R2, B), R2 != "", X > B, not cuttable(K, R1, _), arg_at(K, R1, A),
                          said(P, N, W), A <= P, P < B, P + N = X, label(E, W), reading(K, F, _),
                          slot_role(F, S, R1, _), slot_ok(F, S, C), isa(E, C).
cut_at(K, R1, X) :- compound_cut(K, R1, X), X = #max { X2 : compound_cut(K, R1, X2) }.
% the parser's goal taken into the theme: its reading no longer has the goal it was chosen for
merged(K) :- cut_at(K, R1, X), not has_src(K, after, cut(R1, X)), not compound_cut(K, R1, X).
% the role the words after a cut at X became (report.lp shows it); words said for a role no slot of a
% reading takes, once the world moved them there: not that reading
moved(K, R2, X) :- use(K, R2, cut(_, X), after).
error(K, F, unplaced(R2)) :- moved(K, R2, _), rd(K, F), not takes_role(F, R2).
% the members of one list (tasks of the same words: tcar_asp/nlu/coordination.py) go where the last one goes
% when the world cut that from its words ("take the laptop and the book on the table on the couch": the book
% is on the table, so "on the couch" says where it goes, and the laptop goes there too): a reading of an
% earlier member with no slot for where it goes is not that, and its destination is the last one's
list_next(K, K + 1) :- lu_at(K, P, Q), lu_at(K + 1, P, Q).
goes_with(K, K2) :- list_next(K, K2), moved(K2, _, _), use(K, R1, _), recut(_, R1, _).
goes_with(K, K3) :- list_next(K, K2), goes_with(K2, K3).
error(K, F, unplaced(list)) :- goes_with(K, _), rd(K, F), not destination(F, _).

% a phrase whose first words say which frame element it is, whatever role the parser gave it (templates.lp
% lead_role/3: "move [away from the oven]" a Source, "let go [of the pack of beer]" the Theme), when the task
% says that element nowhere else: it fills that element's slot, not its own
led(K, F, Role, R2) :- lead_role(F, M, R2), rd(K, F), arg_at(K, Role, P), said(P, _, M), use(K, Role, instruction),
                       Role != R2, not has_role(K, R2).
led(K, F, Role, R2) :- verb_lead_role(F, V, M, R2), lu_word(K, V), rd(K, F), arg_at(K, Role, P), said(P, _, M),
                       use(K, Role, instruction), Role != R2, not has_role(K, R2).
% ... or, where the parser gave that element to a phrase of another slot (templates.lp lead_swap/2: "in which room
% is the tv", the parser's Theme "which room" and Location "the tv"), the two phrases trade places
swapped(K, F, Role, R2) :- lead_role(F, M, R2), lead_swap(F, R2), rd(K, F), arg_at(K, Role, P), said(P, _, M),
                           use(K, Role, instruction), use(K, R2, instruction), Role != R2, not lead_said(K, F, R2),
                           slot_role(F, S, Role, _), slot_role(F, S2, R2, _), S != S2,
                           named_in(K, R2, instruction).
% (the other a phrase that names something the world has: "which rooms are there" asks for rooms, "there" no thing)
lead_said(K, F, R2) :- lead_role(F, M, R2), arg_at(K, R2, P), said(P, _, M).
led(K, F, Role, R2) :- swapped(K, F, Role, R2).
led(K, F, Role, R2) :- speaker_theme_reading(F, Role, R2), rd(K, F), use(K, Role, instruction),
                       words(K, Role, instruction, W), speaker_word(W), not has_role(K, R2), not escorted(K, F, _).
led(K, F, R2, Role) :- swapped(K, F, Role, R2).
led_slot(K, F, S) :- led(K, F, _, R2), slot_role(F, S, R2, _).
% (of the roles left: a phrase led to another slot leaves its own to the next role)
fills(K, F, S, Role) :- rd(K, F), slot_role(F, S, Role, P), has_role(K, Role), not led(K, F, Role, _),
                        not led_slot(K, F, S), not which_rest(K, Role),
                        P = #min { P2 : slot_role(F, S, R2, P2), has_role(K, R2), not led(K, F, R2, _),
                                        not which_rest(K, R2) }.
fills(K, F, S, Role) :- led(K, F, Role, R2), slot_role(F, S, R2, _).
slot_head(K, F, S, W)          :- fills(K, F, S, Role), use(K, Role, Src, A), head(K, A, Src, W).
slot_ngram(K, F, S, W, N, H)   :- fills(K, F, S, Role), use(K, Role, Src, A), ngram(K, A, Src, W, N, H).
slot_words(K, F, S, W)         :- fills(K, F, S, Role), use(K, Role, Src, A), words(K, A, Src, W).
main_head(K, F, S, W) :- fills(K, F, S, _), W = #min { W2 : slot_head(K, F, S, W2) }, slot_head(K, F, S, _).
% (the words a slot's argument starts with: "next to" of "next to the tv", "in" of "in the oven")
slot_led_by(K, F, S, M) :- fills(K, F, S, Role), arg_at(K, Role, P), said(P, _, M).

% ---- readings a frame implies (templates.lp carried_reading/3, accompanied_reading/2, state_reading/3,
% particle_reading/3, device_reading/3), each with a permille less than the parser's reading it comes from, the
% parser's own reading ruled out ----
% (a Theme naming anything but the robot, or nothing the world has, "move the sofa to the kitchen", "move the chair
% ...": still what the robot is to move, which the Bringing reading then rules out by its kind or finds missing,
% not words Motion drops; a single word naming nothing, HuRIC's "let 's go", is no such thing)
carried(K, F, F2) :- carried_reading(F, Role, F2), reading(K, F, _), use(K, Role, Src),
                     ngram(K, Role, Src, W, _, 1), label(E, W), not isa(E, robot), not isa(E, speaker).
carried(K, F, F2) :- carried_reading(F, Role, F2), reading(K, F, _), use(K, Role, Src), head(K, Role, Src, W),
                     not label(_, W), not addressee_word(W), not pronoun(W, _), ngram(K, Role, Src, _, 2, _),
                     not named_in(K, Role, Src).
% (an argument's words that name something the world has, of a carried reading's role or a swapped phrase's)
named_in(K, Role, Src) :- ngram(K, Role, Src, W, _, _), label(_, W).
% a companion: a person word right after a companion word outside the task's other arguments ("come to
% the studio with me")
% (where the parser's words of an argument end, and the words of those the world did not cut)
parser_span(K, Role, At, At + N) :- arg_at(K, Role, At), N = #max { N2 : ngram(K, Role, instruction, _, N2, _) }.
role_span(K, Role, A, B) :- parser_span(K, Role, A, B), use(K, Role, instruction).
% (the parser's words, also of an argument the world cut or the dialogue replaced: they are no loose words)
arg_span(K, A, B) :- parser_span(K, Role, A, B), Role != "Cotheme".
% an argument said with an indefinite article first ("a cup": language.lp indefinite_article/1)
article_led(K, Role) :- role_span(K, Role, A, _), said(A, 1, W), indefinite_article(W).
inside_arg(K, P) :- arg_span(K, A, B), said(P, 1, _), A <= P, P < B.
person_word(W) :- pronoun(W, person).
person_word(W) :- speaker_word(W).
person_word(W) :- label(E, W), isa(E, person).
% ... of the task whose argument, or whose own words, were said last before it ("come to the studio with me and
% open the door"; "walk with me to the bedroom", no argument before "with"; "go to the kitchen and come with me"
% is the coming's)
arg_start(K, At) :- arg_at(K, Role, At), Role != "Cotheme".
arg_start(K, At) :- lu_at(K, At, _).
companion_at(P) :- said(P, 1, M), companion_word(M), said(P + 1, 1, W), person_word(W).
% (a companion word, or a marker word below: the words a person is introduced by)
introduced_at(P) :- companion_at(P).
introduced_at(P) :- marker_at(P, _).
last_start(P, A) :- introduced_at(P), A = #max { At : arg_start(_, At), At < P }, arg_start(_, A), A < P.
companion(K, P + 1, W) :- companion_at(P), last_start(P, A), arg_start(K, A), said(P + 1, 1, W), person_word(W),
                          not within_arg(K, P).
% (a companion word may start an argument: "go [with bob to the bedroom]", the parser's one Goal; the words after
% the phrase of the person are then the argument's, world.lp companion_led/3)
within_arg(K, P) :- arg_span(K, A, B), said(P, 1, _), A < P, P < B.
companion_led(K, R1, X) :- companion(K, P, _), arg_at(K, R1, P - 1), cut(K, R1, X, "", _), X = P + 1.
recut_role(K, R1) :- companion_led(K, R1, _).
use(K, R1, cut(R1, X), after) :- companion_led(K, R1, X), has_src(K, after, cut(R1, X)).
accompanied(K, F, F2) :- accompanied_reading(F, F2), reading(K, F, _), companion(K, _, _).
implied(K, F2, W - 1) :- carried(K, F, F2), reading(K, F, W).
% (the words' head: "put [the tv] [on]", "put [the blinds] [all the way down]", not "[on the table]")
switched(K, F, F2) :- state_reading(F, Role, F2), reading(K, F, _), use(K, Role, Src), head(K, Role, Src, W),
                      literal_word(state, W, _).
implied(K, F2, W - 1) :- switched(K, F, F2), reading(K, F, W).
% (the words only the particle, another argument naming a thing the world has in something that opens)
taken_out(K, F, F2) :- particle_reading(F, Role, F2), reading(K, F, _), use(K, Role, Src), words(K, Role, Src, W),
                       out_word(W), ngram(K, R2, _, N, _, 1), R2 != Role, label(E, N), init(hasobject(H, E)),
                       isa(H, openable).
implied(K, F2, W - 1) :- taken_out(K, F, F2), reading(K, F, W).
% (the words a room's name, by the head: "leave the kitchen", not "leave the kitchen towel"; the room's words are
% the other reading's element)
left_room(K, F, F2) :- left_reading(F, Role, F2, _), reading(K, F, _), use(K, Role, instruction),
                       ngram(K, Role, instruction, W, _, 1), label(E, W), isa(E, room).
implied(K, F2, W - 1) :- left_room(K, F, F2), reading(K, F, W).
led(K, F2, Role, R2) :- left_room(K, F, F2), left_reading(F, Role, F2, R2).
error(K, F, left_room) :- left_room(K, F, _).
% (a category said as an indefinite word: "is there anything on the nightstand" asks what is there, templates.lp
% indefinite_reading/4, the words the other reading's element)
indefinite_said(K, F, F2) :- indefinite_reading(F, Role, F2, _), reading(K, F, _), use(K, Role, instruction),
                             head(K, Role, instruction, W), indefinite_word(W), ngram(K, Role, instruction, N, _, 0),
                             label(H, N), place(H).
implied(K, F2, W - 1) :- indefinite_said(K, F, F2), reading(K, F, W).
led(K, F2, Role, R2) :- indefinite_said(K, F, F2), indefinite_reading(F, Role, F2, R2).
error(K, F, indefinite_said) :- indefinite_said(K, F, _).
themeless(K, F, F2) :- themeless_reading(F, V, F2), reading(K, F, _), lu_word(K, V), not has_role(K, "Theme"),
                       has_role(K, _), not untaken(K, F2).
untaken(K, F2) :- themeless_reading(_, _, F2), has_role(K, R), not takes_role(F2, R).
implied(K, F2, W - 1) :- themeless(K, F, F2), reading(K, F, W).
error(K, F, themeless) :- themeless(K, F, _).
operated(K, F, F2) :- device_reading(F, S, F2), reading(K, F, _), slot_role(F, S, Role, _), use(K, Role, Src),
                      head(K, Role, Src, W), label(E, W), isa(E, device), not isa(E, openable).
implied(K, F2, W - 1) :- operated(K, F, F2), reading(K, F, W).
implied(K, F2, W - 1) :- accompanied(K, F, F2), reading(K, F, W).
% a person as the thing taken somewhere: the person, its head a person word and no word of it a thing's, is
% the other reading's element
% (F2's element R2, over the words A..B, the person word W)
escorted_person(K, F, F2, R2, A, B, W) :- escorted_reading(F, Role, F2, R2, To), reading(K, F, _), use(K, Role, Src),
                                          head(K, Role, Src, W), person_word(W), role_span(K, Role, A, B),
                                          has_role(K, To), not thing_said(K, Role).
thing_said(K, Role) :- escorted_reading(_, Role, _, _, _), use(K, Role, Src), ngram(K, Role, Src, W, _, _),
                       label(E, W), not isa(E, person).
escorted(K, F, F2) :- escorted_person(K, F, F2, _, _, _, _).
implied(K, F2, W - 1) :- escorted(K, F, F2), reading(K, F, W).
% a slot said with an indefinite article asks whether something is of a kind (templates.lp kind_reading/3)
kind_asked(K, F, F2) :- kind_reading(F, S, F2), reading(K, F, _), slot_role(F, S, Role, _), article_led(K, Role).
implied(K, F2, W - 1) :- kind_asked(K, F, F2), reading(K, F, W).
% ... and one whose words ask which place (templates.lp which_reading/3: "which room is the sofa in")
% (which_end/3: where those words end)
which_end(K, Role, P + 2) :- arg_at(K, Role, P), said(P, 2, M), which_phrase(M),
                             not lemma_gram(K, Role, instruction, M).
which_end(K, Role, P + 3) :- arg_at(K, Role, P), said(P, 1, Q), place_marker(Q), said(P + 1, 2, M), which_phrase(M),
                             not lemma_gram(K, Role, instruction, M).   % "[in what room] is the milk"
which_said(K, Role) :- which_end(K, Role, _).
% (the rest of such words, that the parser gave a role of its own, is none: "[in which] [room] are [the mugs]", the
% parser's Location, Theme and Place, asks where the mugs are, not which room is meant)
which_rest(K, R2) :- which_end(K, Role, E), parser_span(K, Role, _, B), B < E, parser_span(K, R2, B, C), C <= E,
                     R2 != Role.
% (as said, not by its lemmas: "which rooms are there" asks for the rooms, not where something is)
which_asked(K, F, F2) :- which_reading(F, Role, F2), reading(K, F, _), which_said(K, Role),
                         use(K, Role, instruction).
implied(K, F2, W - 1) :- which_asked(K, F, F2), reading(K, F, W).
error(K, F, which_asked) :- which_asked(K, F, _).
% ... and one whose words end in a word asking whether a place is empty ("is the kitchen table empty?", the
% parser's Being_in_category, Item "the kitchen table empty"): a reading with the thing and where it is, asked
% what is there (report.lp empty_asked/2), not a category to ask for (of a thing the world has)
ends_empty(K, F, S) :- rd(K, F), frame_kind(F, informational), slot_last(K, F, S, W), emptiness_word(W).
error(K, F, empty_asked) :- ends_empty(K, F, S), not located_pair(F, S, _), ends_empty(K, F2, S2),
                            located_pair(F2, S2, _), has_value(K, F2, S2).
% ... and the first task after a where-word and an auxiliary that open the instruction (templates.lp
% where_reading/2: "where did i put the book" asks where it is; it asked "Where should I put the book?")
where_asked(0, F, F2) :- where_reading(F, F2), reading(0, F, _), lu_at(0, P, _), P >= 2, said(0, 1, Q),
                         where_word(Q), said(1, 1, A), question_aux(A).
implied(K, F2, W - 1) :- where_asked(K, F, F2), reading(K, F, W).
error(K, F, where_asked) :- where_asked(K, F, _).
% a reading the words moved by a cut imply (templates.lp cut_reading/2: what is taken to a place is brought)
implied(K, F2, W - 1) :- cut_reading(F, F2), reading(K, F, W), error(K, F, unplaced(_)).
error(K, F, carried) :- carried(K, F, _).
error(K, F, accompanied) :- accompanied(K, F, _).
error(K, F, escorted) :- escorted(K, F, _).
error(K, F, kind_asked) :- kind_asked(K, F, _).
error(K, F, operated) :- operated(K, F, _).
% a frame element the parser did not give, introduced by its marker word (templates.lp role_marker/3) after
% the task's own words: the person named right after it ("give the remote to Alice"); every argument the
% parser or the dialogue gave has a confidence
given_role(K, Role) :- confidence(K, Role, _).
marker_at(P, M) :- said(P, 1, M), role_marker(_, _, M).
% (the slot the role fills has no given role at all: "bring the milk to the kitchen" keeps its Goal)
slot_given(K, F, Role) :- role_marker(F, Role, _), slot_role(F, S, Role, _), slot_role(F, S, R2, _), given_role(K, R2).
marked(K, Role, P + 1, W) :- marker_at(P, M), last_start(P, A), arg_start(K, A), role_marker(F, Role, M),
                             reading(K, F, _), not slot_given(K, F, Role), said(P + 1, 1, W), person_word(W).
% ... and a reading with no role for the person so marked, where another reading has one, is at fault ("take the mug
% to alice": the parser's Taking, 0.58, has no place for Alice and had only picked the mug up; the Bringing, 0.41,
% hands it to her)
% ... as is a reading with nowhere for a thing to go, given a person as the role that says where it goes in another
% reading ("take the mug to alice and the book to bob", two Takings with the Goals "to alice" and "to bob", were two
% things to hold at once; a place said so may still describe where the thing is: "take the mug to the kitchen table")
error(K, F, goes_nowhere(Role)) :- given_role(K, Role), head(K, Role, _, W), person_word(W), rd(K, F), known(F),
                                   frame_kind(F, action), not takes_role(F, Role), not destination(F, _), rd(K, F2),
                                   destination(F2, S), slot_role(F2, S, Role, _).
% (of a person in no argument: "give the remote to Alice" has her as its Recipient, which the Bringing's marker finds too)
unclaimed_mark(K, Role) :- marked(K, Role, P, _), not inside_arg(_, P).
marked_taken(K, F) :- unclaimed_mark(K, Role), rd(K, F), takes_role(F, Role).
error(K, F, unmarked) :- unclaimed_mark(K, _), rd(K, F), known(F), frame_kind(F, action), not marked_taken(K, F).
% a literal the parser did not give, said right after the task's own words where no argument starts
% ("turn left", "go back"): the argument of the first role of the slot it fills
arg_starts(P) :- arg_at(_, _, P).
literal_after(K, F, Role, P, W) :- lu_at(K, _, P), said(P, 1, W), not arg_starts(P), reading(K, F, _),
                                   literal(F, S, Kind), literal_word(Kind, W, _), slot_role(F, S, Role, 1),
                                   not given_role(K, Role).
found_role(K, Role, P, W) :- literal_after(K, _, Role, P, W).
% the thing a state is said of, a pronoun the parser left out right before the state's words where no argument
% starts ("take the mug and check if it is off", the parser's Desired_state "is off" alone, had asked "What should
% I check?"): the argument of the first role of a slot the frame requires and no given role fills
state_subject(K, F, Role, A - 1, W) :- reading(K, F, _), literal(F, S2, state), fills(K, F, S2, R2), arg_at(K, R2, A),
                                       said(A - 1, 1, W), pronoun(W, thing), not arg_starts(A - 1), required(F, S),
                                       S != S2, slot_role(F, S, Role, 1), not slot_told(K, F, S).
slot_told(K, F, S) :- reading(K, F, _), slot_role(F, S, R, _), given_role(K, R).
slot_told(K, F, S) :- reading(K, F, _), slot_role(F, S, R, _), hint_ref(K, R, _).
found_role(K, Role, P, W) :- state_subject(K, _, Role, P, W).

% the person so found is an argument of the task, at its position: the companion as the frame element
% FrameNet names Cotheme (HuRIC: "come with me" has the Cotheme "with me"), which the Cotheme template's
% slot takes; a marked person as its marker's role
found_role(K, "Cotheme", P, W) :- companion(K, P, W).
found_role(K, R2, A, W) :- escorted_person(K, _, _, R2, A, _, W).
found_span(K, R2, A, B) :- escorted_person(K, _, _, R2, A, B, _).
found_role(K, Role, P, W) :- marked(K, Role, P, W).
% ... and the words it stands in, reported as the argument (report.lp found_arg/4): "to alice", "with me", "left"
found_span(K, Role, P - 1, P + 1) :- marked(K, Role, P, _).
found_span(K, "Cotheme", P - 1, P + 1) :- companion(K, P, _).
found_span(K, Role, P, P + 1) :- literal_after(K, _, Role, P, _).
found_span(K, Role, P, P + 1) :- state_subject(K, _, Role, P, _).
% the last phrase of the place a relative clause of a thing says, a place the place before it is not in or on, where
% the thing's task is told nowhere for it to go: where it goes ("put the mug which is on the coffee table in the
% sink", spaCy's "in the sink" the clause's: the mug there goes in the sink, where it asked "Where should I put the
% mug?"; "the book which is on the table in the living room" stays where it is said to be)
clause_cut(K, A, X, B) :- relative_after(K2, _, K, _), reading(K2, F2, _), located_pair(F2, _, L2),
                          slot_role(F2, L2, RL, _), parser_span(K2, RL, A, B), said(X, 1, M), place_marker(M),
                          A < X, X < B - 1.
first_place(K, A, X, Q) :- clause_cut(K, A, X, _), said(A, 1, M), place_marker(M), said(P, N, W), A < P, P + N <= X,
                           label(Q, W).
last_place(K, X, B, H) :- clause_cut(K, _, X, B), said(P, N, W), X < P, P + N = B, label(H, W), place(H).
clause_end(K, A, X, B) :- clause_cut(K, A, X, B), first_place(K, A, X, _), last_place(K, X, B, _).
placed_before(K, X, B) :- clause_end(K, A, X, B), first_place(K, A, X, Q), last_place(K, X, B, H), located(Q, H).
clause_goal(K, Role, X, B) :- clause_end(K, _, X, B), not placed_before(K, X, B), reading(K, F, _), destination(F, S),
                              slot_role(F, S, Role, 1), not slot_told(K, F, S).
words(K, Role, instruction, W) :- clause_goal(K, Role, X, B), said(X, B - X, W).
head(K, Role, instruction, W) :- clause_goal(K, Role, _, B), said(B - 1, 1, W).
ngram(K, Role, instruction, W, N, 1) :- clause_goal(K, Role, X, B), said(P, N, W), X <= P, P + N = B.
ngram(K, Role, instruction, W, N, 0) :- clause_goal(K, Role, X, B), said(P, N, W), X <= P, P + N < B.
role_at(K, Role, X) :- clause_goal(K, Role, X, _).
found_span(K, Role, X, B) :- clause_goal(K, Role, X, B).
words(K, Role, instruction, W) :- found_role(K, Role, _, W).
head(K, Role, instruction, W) :- found_role(K, Role, _, W).
ngram(K, Role, instruction, W, 1, 1) :- found_role(K, Role, _, W).
% where each argument said in the instruction starts: the parser's (arg_at/3) and those found here
role_at(K, Role, At) :- arg_at(K, Role, At).
role_at(K, Role, At) :- found_role(K, Role, At, _).

% ---- literal slots (states, directions, words) ----
state_checked(F) :- state_ok(F, _).
lit(K, F, S, V) :- literal(F, S, Kind), Kind != words, slot_ngram(K, F, S, W, _, _), literal_word(Kind, W, V),
                   state_ok(F, V).
lit(K, F, S, V) :- literal(F, S, Kind), Kind != words, slot_ngram(K, F, S, W, _, _), literal_word(Kind, W, V),
                   not state_checked(F).
lit(K, F, S, W) :- literal(F, S, words), slot_head(K, F, S, W).
lit_value(K, F, S, V) :- lit(K, F, S, _), V = #min { V2 : lit(K, F, S, V2) }.
% words of a literal slot that say a literal of another kind only are a fault of the reading ("follow alice and
% turn around", the parser's switching, its Operational_state "around": a turn, where it asked "What should I switch
% around?")
error(K, F, other_literal(S)) :- rd(K, F), literal(F, S, Kind), Kind != words, fills(K, F, S, _), not lit(K, F, S, _),
                                 slot_ngram(K, F, S, W, _, _), literal_word(Kind2, W, _), Kind2 != Kind,
                                 not kind_word(K, F, S, Kind).
kind_word(K, F, S, Kind) :- literal(F, S, Kind), slot_ngram(K, F, S, W, _, _), literal_word(Kind, W, _).
% the lexical unit settles the state ("open the fridge", "deactivate the oven")
lu_value(K, F, S, V) :- literal(F, S, state), rd(K, F), not lit(K, F, S, _), lu(K, W), lu_state(F, W, V).
lu_value(K, F, S, V) :- literal(F, S, state), rd(K, F), not lit(K, F, S, _), not lu_full(K, F),
                        lu_word(K, W), lu_state(F, W, V).
lu_full(K, F) :- rd(K, F), lu(K, W), lu_state(F, W, _).

% ---- referring words: pronouns, the speaker, labels ----
fixed_slot(K, F, S) :- fills(K, F, S, Role), hint_ref(K, Role, _), not literal(F, S, _).
pron(K, F, S, Kind) :- pron_head(K, F, S, W), pronoun(W, Kind), not literal(F, S, _), not fixed_slot(K, F, S),
                       not self_named(K, F, S), not which_slot_said(K, F, S).
% (words asking which place refer to nothing: "[in which] room are the mugs", the question copied for each mug,
% had taken the mug before as where the next one is)
which_slot_said(K, F, S) :- fills(K, F, S, Role), which_said(K, Role).
% the pronoun a slot refers by: its head, or the one after a head saying every one ("all of them", "both of them")
pron_head(K, F, S, W) :- slot_head(K, F, S, W), pronoun(W, _).
pron_head(K, F, S, W) :- slot_head(K, F, S, U), universal_word(U), slot_ngram(K, F, S, W, 1, _), pronoun(W, _).
pron_head(K, F, S, W) :- slot_head(K, F, S, U), pair_word(U), slot_ngram(K, F, S, W, 1, _), pronoun(W, _).
% "in one of the drawers": the pronoun's own words name what it refers to, an individual suiting the slot
self_named(K, F, S) :- slot_head(K, F, S, W), pronoun(W, _), slot_ngram(K, F, S, W2, _, 0), label(E, W2),
                       slot_ok(F, S, C), isa(E, C), not literal(F, S, _).
% "the blue one" after "the red mug": its words read with the noun "one" stands for (the driver's one_gram/5)
% name an individual by more than that noun ("blue mug", not "mug"): that one, not the antecedent
one_named(K, F, S, E, N) :- slot_head(K, F, S, W), pronoun(W, _), fills(K, F, S, Role), use(K, Role, Src, A),
                            one_gram(K, A, Src, G, N), N > 1, label(E, G), slot_ok(F, S, C), isa(E, C),
                            not literal(F, S, _), not fixed_slot(K, F, S).
self_named(K, F, S) :- one_named(K, F, S, _, _).
cand0(K, F, S, E) :- one_named(K, F, S, E, N), N = #max { N2 : one_named(K, F, S, _, N2) }.
% ... and, with no noun before it for "one" to stand for ("where is the red one", said first), the individuals whose
% names start with a word said before it (kb/fluents/label_word.rq: "red" of the red mug) that suit the slot
one_described(K, F, S, E) :- slot_head(K, F, S, W), pronoun(W, thing), fills(K, F, S, Role), use(K, Role, Src, A),
                             attribute(K, A, Src, D), label_word(E, D), slot_ok(F, S, C), isa(E, C),
                             not one_gram(K, A, Src, _, _), not literal(F, S, _), not fixed_slot(K, F, S).
self_named(K, F, S) :- one_described(K, F, S, _).
cand0(K, F, S, E) :- one_described(K, F, S, E).
speaker_slot(K, F, S) :- slot_head(K, F, S, W), speaker_word(W), not literal(F, S, _),
                         not fixed_slot(K, F, S), not pron(K, F, S, _).
speaker_slot(K, F, S) :- slot_words(K, F, S, W), hither_word(W), slot_kind(F, S, person), not literal(F, S, _),
                         not fixed_slot(K, F, S).
speaker_slot(K, F, S) :- slot_words(K, F, S, W), lu_word(K, V), hither_with(V, W), slot_kind(F, S, person),
                         not literal(F, S, _), not fixed_slot(K, F, S).
speaker_slot(K, F, S) :- slot_words(K, F, S, W), thence_word(W), slot_role(F, S, "Source", _),
                         slot_kind(F, S, person), not literal(F, S, _), not fixed_slot(K, F, S).
robot_slot(K, F, S) :- slot_head(K, F, S, W), addressee_word(W), slot_ok(F, S, robot), not literal(F, S, _),
                       not fixed_slot(K, F, S), not pron(K, F, S, _).
robot_slot(K, F, S) :- slot_head(K, F, S, W), robot_part_word(W), slot_ngram(K, F, S, Y, 1, 0),
                       addressee_possessive(Y), slot_ok(F, S, robot), not literal(F, S, _), not fixed_slot(K, F, S),
                       not pron(K, F, S, _).
% "something", "a little bit": said, but naming nothing, so the slot is asked about (or inferred) as an
% unsaid one
names_nothing(W) :- indefinite_word(W).
names_nothing(W) :- measure_word(W).
vague(K, F, S) :- main_head(K, F, S, W), names_nothing(W), not literal(F, S, _), not fixed_slot(K, F, S),
                  not person_somewhere(K, F, S).
% ... but not an indefinite word for a person with words naming a place, in a task to do ("bring the mug to anyone in
% the kitchen", "give it to someone at the dining table"): a person there, as "a person in the kitchen" is
% (class_said/4), where it asked "Who should I bring the mug to?"
person_indefinite(K, F, S) :- main_head(K, F, S, W), indefinite_word(W), query_kind(W, person),
                              slot_ok(F, S, person), frame_kind(F, action).
person_somewhere(K, F, S) :- person_indefinite(K, F, S), slot_ngram(K, F, S, G, _, 0), label(H, G), place(H).
% ... or with a relative clause saying so ("follow whoever is in the kitchen": clause_place/5)
person_somewhere(K, F, S) :- person_indefinite(K, F, S), fills(K, F, S, Role), relative_after(_, _, K, Role).
% (a word saying only that it goes off, as all the words of a slot of where it goes: "put the mug away", not "move
% away from the oven", nor "go away", away from the speaker: speaker_slot/3)
vague(K, F, S) :- slot_words(K, F, S, W), off_word(W), not literal(F, S, _), not fixed_slot(K, F, S),
                  not slot_role(F, S, "Source", _).
returned(K, F, S) :- slot_words(K, F, S, W), return_word(W), destination(F, S), not literal(F, S, _),
                     not fixed_slot(K, F, S), not speaker_slot(K, F, S).
% ... also said as the slot that may stand instead of it ("put it back", the parser's Area "back")
returned(K, F, S) :- destination(F, S), instead(F, S, S2), slot_words(K, F, S2, W), return_word(W),
                     not fills(K, F, S, _), not fixed_slot(K, F, S).
% ... and said as a clause of where the thing was, right after it ("put the book where it was": where_clause/4, its verb
% a language.lp past_copula/1, its subject a pronoun), where it asked "Where should I put the book?"
returned(K, F, S) :- destination(F, S), chosen(K, F), where_clause(K2, R2, K, _), lu(K2, W), past_copula(W),
                     head(K2, R2, instruction, H), pronoun(H, thing), not fills(K, F, S, _), not fixed_slot(K, F, S).
vague(K, F, S) :- returned(K, F, S).
% where a thing is, asked about, said with no word that says where and no word the world knows ("there are
% two couches [facing one another]", the parser's Location): it says nothing of where, as if unsaid
where_slot(F, S) :- frame_kind(F, informational), located_pair(F, _, S).
where_word_at(P) :- said(P, _, M), place_marker(M).
where_word_at(P) :- said(P, _, M), goal_marker(M).
names_some(K, F, S) :- slot_ngram(K, F, S, W, _, _), label(_, W).
names_some(K, F, S) :- slot_ngram(K, F, S, W, _, _), literal_word(_, W, _).
vague(K, F, S) :- where_slot(F, S), fills(K, F, S, Role), arg_at(K, Role, P), not where_word_at(P),
                  not names_some(K, F, S), not pron(K, F, S, _), not speaker_slot(K, F, S), not robot_slot(K, F, S),
                  not fixed_slot(K, F, S).
% ... and so does a word for the whole home the world names nothing by (language.lp everywhere_word/1)
vague(K, F, S) :- place_slot(F, S), main_head(K, F, S, W), everywhere_word(W), not label(_, W).
place_slot(F, S) :- slot_kind(F, S, place).
place_slot(F, S) :- located_pair(F, _, S).
% "what is on the kitchen table?": the slot of an informational frame is what is asked for, not a thing
queried(K, F, S) :- main_head(K, F, S, W), query_word(W), frame_kind(F, informational), not literal(F, S, _),
                    not fixed_slot(K, F, S).
queried(K, F, S) :- which_slot_said(K, F, S), frame_kind(F, informational), not literal(F, S, _),
                    not fixed_slot(K, F, S).
% ... and so is a thing said as an indefinite word with the place it is asked of inside its words, no place said
% apart ("is there anything in the fridge", the parser's Theme "anything in the fridge": what is in the fridge,
% not "What are you looking for?"); that place fills where
% (the place their longest words naming any name: "is there anything on the kitchen table" is the kitchen table,
% not also the kitchen and every table; "is there anything on the table", three tables, is each of them in turn,
% report.lp each_of/3)
queried(K, F, S) :- asked_inside(K, F, S, _, _).
inner_gram(K, F, S, G, N) :- main_head(K, F, S, W), indefinite_word(W), frame_kind(F, informational),
                             located_pair(F, S, L), not fills(K, F, L, _), slot_ngram(K, F, S, G, N, 0), label(H, G),
                             place(H).
inner_place(K, F, S, H) :- inner_gram(K, F, S, G, N), label(H, G), place(H),
                           N = #max { N2 : inner_gram(K, F, S, _, N2) }.
asked_inside(K, F, S, L, H) :- inner_place(K, F, S, H), located_pair(F, S, L),
                               #count { H2 : inner_place(K, F, S, H2) } = 1.
inferred(K, F, L, H) :- asked_inside(K, F, _, L, H), absent(K, F, L).
% ... or, asking for people, with the whole home inside its words, which the world names nothing by ("is there
% anyone in the house": everyone, report.lp home_people_asked/1)
queried(K, F, S) :- home_inside(K, F, S).
home_inside(K, F, S) :- main_head(K, F, S, W), indefinite_word(W), query_kind(W, person), frame_kind(F, informational),
                        located_pair(F, S, L), not fills(K, F, L, _), slot_ngram(K, F, S, H, 1, 0), everywhere_word(H),
                        not label(_, H).
% ... and so is one with the place said apart ("are you carrying anything", the parser's Theme "anything" and
% Location "you"; "is anyone in the kitchen"): what is there, not "What are you looking for?"
queried(K, F, S) :- main_head(K, F, S, W), indefinite_word(W), frame_kind(F, informational), located_pair(F, S, L),
                    fills(K, F, L, _), not literal(F, S, _), not fixed_slot(K, F, S).
lexical(K, F, S) :- fills(K, F, S, _), not literal(F, S, _), not pron(K, F, S, _),
                    not speaker_slot(K, F, S), not robot_slot(K, F, S), not fixed_slot(K, F, S), not vague(K, F, S),
                    not queried(K, F, S).

% the longest n-gram containing the head that is some individual's label wins
match(K, F, S, E, N) :- lexical(K, F, S), slot_ngram(K, F, S, W, N, 1), label(E, W),
                        not only_after_except(K, F, S, W).
best_match(K, F, S, N) :- match(K, F, S, _, _), N = #max { N2 : match(K, F, S, _, N2) }.
cand0(K, F, S, E) :- match(K, F, S, E, N), best_match(K, F, S, N), not in_room_side(K, F, S),
                     not portal_side(K, F, S), not portion_side(K, F, S).
% a portion word said as the head before "of" and the name of a thing that suits the slot ("bring me a glass of milk",
% "find a bottle of water"; language.lp portion_word/1): the thing, where it brought an empty glass
portion_gram(K, F, S, E, N) :- lexical(K, F, S), main_head(K, F, S, W), portion_word(W), slot_span(K, F, S, A, B),
                               said(P, 1, W), A <= P, said(P + 1, 1, O), of_word(O), said(Q, N, G), P + 1 < Q,
                               Q + N <= B, label(E, G), slot_ok(F, S, C), isa(E, C).
% (not where a thing the word names is held where that thing is: then that is the thing's portion, "find a bottle of
% water", a bottle and water side by side on HuRIC's map: the bottle, as HuRIC's gold plans have it five times of seven)
portion_held(K, F, S, E) :- portion_gram(K, F, S, E, _), main_head(K, F, S, W), label(C, W), C != E,
                            init(hasobject(H, C)), init(hasobject(H, E)).
portion_free(K, F, S, E, N) :- portion_gram(K, F, S, E, N), not portion_held(K, F, S, E).
portion_of(K, F, S, E) :- portion_free(K, F, S, E, N), N = #max { N2 : portion_free(K, F, S, _, N2) }.
portion_side(K, F, S) :- portion_of(K, F, S, _).
cand0(K, F, S, E) :- portion_of(K, F, S, E).
% a portal said as the head after the name of a thing, no individual called by both ("close the fridge door";
% "the bathroom door" is one): the thing, not the doors the head alone names (language.lp portal_word/1); a
% thing that does not open is then told so ("open the oven door"), a room's door is a door in it
portal_of(K, F, S, E) :- lexical(K, F, S), main_head(K, F, S, W), portal_word(W), best_match(K, F, S, 1),
                         modifier(K, F, S, E, _), not isa(E, room).
portal_side(K, F, S) :- portal_of(K, F, S, _).
cand0(K, F, S, E) :- portal_of(K, F, S, E).
% the head names only a room and other words a place in it that suits the slot ("put it on the
% bathroom sink"), in a slot where a room is the rarer reading (templates.lp room_last/2): that place
room_head(K, F, S) :- room_last(F, S), best_match(K, F, S, N),
                      #count { E : match(K, F, S, E, N), not isa(E, room) } = 0.
in_room_match(K, F, S, E, N) :- room_head(K, F, S), slot_ngram(K, F, S, W, N, 0), label(E, W), not isa(E, room),
                                slot_ok(F, S, C), isa(E, C), in_room(E, R), match(K, F, S, R, _).
in_room_side(K, F, S) :- in_room_match(K, F, S, _, _).
cand0(K, F, S, E) :- in_room_match(K, F, S, E, N), N = #max { N2 : in_room_match(K, F, S, _, N2) }.
% no label holds the head ("to the left of the table", "the mobile phone"): the longest
% other n-gram naming an individual that suits the slot
side_gram(K, F, S, E, N, W) :- lexical(K, F, S), not best_match(K, F, S, _), slot_ngram(K, F, S, W, N, 0),
                               label(E, W), not clause_gram(K, F, S, W), not class_said(K, F, S, _).
side_name(K, F, S, E, N) :- side_gram(K, F, S, E, N, _).
side_match(K, F, S, E, N) :- side_name(K, F, S, E, N), slot_ok(F, S, C), isa(E, C).
% ... but not in a clause of another task said inside the words ("find the black cushion [which is on the
% bed]": the bed is where the cushion is, not what is sought); the clause's own task says that
clause_at(K, Role, Q, B) :- role_span(K, Role, A, B), lu_at(K2, Q, _), K2 != K, A < Q, Q < B.
clause_gram(K, F, S, W) :- fills(K, F, S, Role), clause_at(K, Role, Q, B), slot_ngram(K, F, S, W, _, 0),
                           said(P, N, W), Q < P, P + N <= B, not before_clause(K, Role, W).
before_clause(K, Role, W) :- clause_at(K, Role, Q, _), role_span(K, Role, A, _), said(P, N, W), A <= P, P + N <= Q.
best_side(K, F, S, N) :- side_match(K, F, S, _, _), N = #max { N2 : side_match(K, F, S, _, N2) }.
cand0(K, F, S, E) :- side_match(K, F, S, E, N), best_side(K, F, S, N).
% ... none suiting it: the longest of those, which the slot's kind then rules out ("put the remote next to the
% tv": "I cannot put things on the tv.", not "There is no next in this world.")
some_side(K, F, S) :- side_match(K, F, S, _, _).
% (not a place said after the head to say where the thing is: "give the book to the man [in the kitchen]", no man,
% said "The kitchen is not a person."; such a place that suits the slot stays its side match: "take my jacket from
% the jacket hook [in my bedroom]" takes it from the bedroom)
unfit_name(K, F, S, E, N) :- side_gram(K, F, S, E, N, W), not placing_gram(K, F, S, W).
placing_gram(K, F, S, W) :- slot_span(K, F, S, _, B), fills(K, F, S, Role), region_phrase(K, Role, X, M, _),
                            within_marker(M), slot_ngram(K, F, S, W, _, 0), said(P, _, W), X < P, P < B.
side_unfit(K, F, S, N) :- unfit_name(K, F, S, _, _), not some_side(K, F, S),
                          N = #max { N2 : unfit_name(K, F, S, _, N2) }.
cand0(K, F, S, E) :- side_unfit(K, F, S, N), unfit_name(K, F, S, E, N).
cand0(K, F, S, U) :- speaker_slot(K, F, S), isa(U, speaker).
cand0(K, F, S, U) :- robot_slot(K, F, S), isa(U, robot).
cand0(K, F, S, E) :- fills(K, F, S, Role), hint_ref(K, Role, E), not literal(F, S, _).

% a pronoun takes the value of the compatible slot of the most recent earlier task
% (the same slot first: "take the pen and bring it to me")
ante(K, F, S, K2, S2) :- pron(K, F, S, PK), option(coreference), chosen(K2, F2), K2 < K,
                         fills(K2, F2, S2, _), slot_kind(F2, S2, SK), pronoun_fits(PK, SK), chosen_value(K2, S2, _),
                         not where_queried(K, F, S).
% (but the word asking where, as the place of a question, is what is asked: "take the mug and tell me where the book
% is", the parser's Location "where", had asked whether the book is on the kitchen table)
where_queried(K, F, S) :- main_head(K, F, S, W), where_word(W), frame_kind(F, informational), fills(K, F, S, _).
% (a relative word: the argument it follows, a thing or a place: "what is on [the table] [that is in the
% kitchen]", relative_after/4 below)
ante(K, F, S, K2, S2) :- pron(K, F, S, _), option(coreference), fills(K, F, S, Role), relative_after(K, Role, K2, R2),
                         chosen(K2, F2), fills(K2, F2, S2, R2), chosen_value(K2, S2, _).
% antecedents whose individual suits this slot come first ("put the keys in the fridge and close it")
ante_fits(K, F, S, K2, S2) :- ante(K, F, S, K2, S2), chosen_value(K2, S2, E), slot_ok(F, S, C), isa(E, C).
some_fitting(K, F, S) :- ante_fits(K, F, S, _, _).
ante_ok(K, F, S, K2, S2) :- ante_fits(K, F, S, K2, S2).
ante_ok(K, F, S, K2, S2) :- ante(K, F, S, K2, S2), not some_fitting(K, F, S), not some_said(K, F, S).
ante_task(K, F, S, KM) :- ante_ok(K, F, S, _, _), not some_rel_ante(K, F, S),
                          KM = #max { K2 : ante_ok(K, F, S, K2, _) }.
% ... but a relative word's is the task whose argument it is said in or right after ("take the mug [that is
% on the table] and the book": the mug, not the book, whose task comes later; language.lp relative_word/1)
% (relative_after(K, Role, K2, R2): K's Role is a relative word said in or right after K2's R2)
relative_after(K, Role, K2, R2) :- arg_at(K, Role, P), head(K, Role, instruction, W), relative_word(W),
                                   in_or_after(K2, R2, P), K2 != K.
% ... or one that is its own antecedent, said first in the argument (language.lp own_antecedent/1: "follow [whoever] is
% in the kitchen")
relative_after(K, Role, K2, R2) :- arg_at(K, Role, P), head(K, Role, instruction, W), own_antecedent(W),
                                   arg_at(K2, R2, P), K2 != K.
% (in_or_after(K, Role, P): token P is said inside K's Role's words, not first, or right after them)
in_or_after(K, Role, P) :- parser_span(K, Role, A, B), said(P, 1, _), A < P, P <= B.
rel_ante(K, F, S, K2) :- pron(K, F, S, _), fills(K, F, S, Role), relative_after(K, Role, K2, _),
                         ante_ok(K, F, S, K2, _).
some_rel_ante(K, F, S) :- rel_ante(K, F, S, _).
ante_task(K, F, S, KM) :- some_rel_ante(K, F, S), KM = #max { K2 : rel_ante(K, F, S, K2) }.
ante_rank(K, F, S, K2, S2, 0) :- ante_ok(K, F, S, K2, S2), ante_task(K, F, S, K2), S2 = S.
ante_rank(K, F, S, K2, S2, 1) :- ante_ok(K, F, S, K2, S2), ante_task(K, F, S, K2), S2 != S.
best_rank(K, F, S, R) :- ante_rank(K, F, S, _, _, _), R = #min { R2 : ante_rank(K, F, S, _, _, R2) }.
ante_slot(K, F, S, K2, SM) :- best_rank(K, F, S, R), ante_task(K, F, S, K2),
                              SM = #min { S2 : ante_rank(K, F, S, K2, S2, R) }.
cand0(K, F, S, E) :- ante_slot(K, F, S, K2, S2), chosen_value(K2, S2, E).
resolved(K, F, S, K2) :- ante_slot(K, F, S, K2, _).

% no earlier task argument suits it: the nearest individual named before the pronoun anywhere in the
% instruction that suits the slot ("i lost my ring ... can you search for it", "i need some cutlery
% can you get me some", "i want to jump in the shower can you turn it on")
mention(E, P, N) :- said(P, N, W), label(E, W), not not_a_mention(W), option(coreference).
% the verbs of the tasks ("watch the tv"), and words language.lp says never name a thing ("can you")
not_a_mention(W) :- lu_word(_, W).
not_a_mention(W) :- function_word(W).
inner_mention(P, N) :- mention(_, P, N), mention(_, P2, N2), P2 <= P, P + N <= P2 + N2, N2 > N.
pron_at(K, F, S, At) :- pron(K, F, S, _), fills(K, F, S, Role), use(K, Role, instruction), role_at(K, Role, At).
ent_kind(E, thing)  :- isa(E, object).
ent_kind(E, place)  :- place(E), not isa(E, person).
ent_kind(E, person) :- isa(E, person).
said_cand(K, F, S, E, P, N) :- pron_at(K, F, S, At), pron(K, F, S, PK), not some_fitting(K, F, S),
                               mention(E, P, N), not inner_mention(P, N), P + N <= At,
                               ent_kind(E, EK), pronoun_fits(PK, EK), slot_kind(F, S, EK),
                               slot_ok(F, S, C), isa(E, C).
% ... of those a mention names, the ones it names by their primary name, as for a slot's own words ("the mug
% is dirty, put it in the sink": the mug, not also the red and the blue mug)
named_mention(E, P, N) :- mention(E, P, N), said(P, N, W), name(E, W).
named_cand(K, F, S, P, N) :- said_cand(K, F, S, E, P, N), named_mention(E, P, N).
said_ante(K, F, S, E, P + N) :- said_cand(K, F, S, E, P, N), named_mention(E, P, N).
said_ante(K, F, S, E, P + N) :- said_cand(K, F, S, E, P, N), not named_cand(K, F, S, P, N).
some_said(K, F, S) :- said_ante(K, F, S, _, _).
said_near(K, F, S, M) :- some_said(K, F, S), M = #max { End : said_ante(K, F, S, _, End) }.
cand0(K, F, S, E) :- said_ante(K, F, S, E, M), said_near(K, F, S, M).
% none there either: what the conversation's instruction before this one was about, the latest first, that
% suits the slot ("bring me a mug", then "put it on the table": the mug)
earlier_cand(K, F, S, E, R) :- pron(K, F, S, PK), not resolved(K, F, S, _), not some_said(K, F, S), earlier(E, R),
                               ent_kind(E, EK), pronoun_fits(PK, EK), slot_kind(F, S, EK), slot_ok(F, S, C),
                               isa(E, C), not isa(E, speaker), not isa(E, robot), option(coreference).
cand0(K, F, S, E) :- earlier_cand(K, F, S, E, R), R = #min { R2 : earlier_cand(K, F, S, _, R2) }.

% ---- which candidates fit: the slot's classes, then the rest of the instruction and the world ----
fitting(K, F, S, E) :- cand0(K, F, S, E), slot_ok(F, S, C), isa(E, C), not kind_said(K, F, S),
                       not excluded(K, F, S, E).
% ... and, said near it, what the slot may be by (templates.lp near_ok/3: "put the book [next to the tv]")
fitting(K, F, S, E) :- cand0(K, F, S, E), near_ok(F, S, C), isa(E, C), near_said(K, F, S), not kind_said(K, F, S),
                       not excluded(K, F, S, E).
near_said(K, F, S) :- slot_led_by(K, F, S, M), nearness_marker(M).   % (report.lp near_asked/2 too)
% the words are the primary name of some fitting candidate: those only
named_as(K, F, S, E, W) :- fitting(K, F, S, E), best_match(K, F, S, N), match(K, F, S, E, N),
                           slot_ngram(K, F, S, W, N, 1), name(E, W).
by_name(K, F, S, E) :- named_as(K, F, S, E, _).
some_by_name(K, F, S) :- by_name(K, F, S, _).
% ... and of those, the ones named by the words as said, not only by their lemmas: "the glasses" is the
% glasses, not also the glass
slot_lemma_gram(K, F, S, W) :- fills(K, F, S, Role), use(K, Role, Src, A), lemma_gram(K, A, Src, W).
said_name(K, F, S, E) :- named_as(K, F, S, E, W), not slot_lemma_gram(K, F, S, W).
some_said_name(K, F, S) :- said_name(K, F, S, _).
ok_cand(K, F, S, E) :- fitting(K, F, S, E), not some_by_name(K, F, S).
ok_cand(K, F, S, E) :- by_name(K, F, S, E), not some_said_name(K, F, S).
ok_cand(K, F, S, E) :- said_name(K, F, S, E).
% ... but a word said before the head that no name has ("bring me the green mug": the mug, the red mug and
% the blue mug) says the speaker tells them apart by something the world does not know: the primary name does not
% decide for them (a which-question, unless other words say which); the words as said still do ("the horn glasses"
% is the glasses, not the glass)
slot_attribute(K, F, S, W) :- fills(K, F, S, Role), use(K, Role, Src, A), attribute(K, A, Src, W).
unknown_attribute(K, F, S) :- lexical(K, F, S), slot_attribute(K, F, S, W), not label(_, W), not label_word(_, W).
ok_cand(K, F, S, E) :- fitting(K, F, S, E), unknown_attribute(K, F, S), label(E, W), slot_ngram(K, F, S, W, _, 1),
                       not slot_lemma_gram(K, F, S, W).
some_ok(K, F, S) :- ok_cand(K, F, S, _).
type_error(K, F, S, E) :- cand0(K, F, S, E), not some_ok(K, F, S), not kind_said(K, F, S).

located(O, H) :- init(hasobject(H, O)).
located(O, R) :- init(hasobject(H, O)), room_of(H, R).
located(O, R) :- init(holds(O)), robot_room(R).
robot_room(R) :- init(at_robot(P)), room_of(P, R).
located(O, R) :- init(holds(O)), isa(R, robot).
located(H, P) :- person_at(H, P).
located(E, R) :- in_room(E, R).

% where the words place it, and the room an earlier task goes to, decide among the named candidates
% (pool narrow: ok_cand, the primary names first); when they place none of those, among all that fit the
% words (pool wide): "take the mug from the living room" is the mug there, though another is called just
% "mug"
pool(narrow, K, F, S, E) :- ok_cand(K, F, S, E).
pool(wide, K, F, S, E) :- fitting(K, F, S, E).
% "the mug" with Source "the kitchen table"; "the mug on the kitchen table" (words without the head)
fit(P, K, F, T, O, 100) :- located_pair(F, T, S), pool(P, K, F, T, O), pool(P, K, F, S, H), located(O, H).
fit(P, K, F, S, H, 100) :- located_pair(F, T, S), pool(P, K, F, S, H), pool(P, K, F, T, O), located(O, H).
modifier(K, F, S, H, N) :- lexical(K, F, S), slot_ngram(K, F, S, W, N, 0), label(H, W),
                           not only_after_except(K, F, S, W).
% (a place phrase said after a slot of every one, of a role no slot of the reading takes, narrows it as if said
% in it: "turn everything off [in the kitchen]", the parser's Agent, as "switch off everything in the kitchen")
stray_place(K, F, S, Role) :- universal(K, F, S), slot_span(K, F, S, _, B), arg_at(K, Role, P), P >= B,
                              said(P, 1, M), place_marker(M), rd(K, F), not fills(K, F, _, Role),
                              use(K, Role, instruction).
modifier(K, F, S, H, N) :- stray_place(K, F, S, Role), ngram(K, Role, instruction, W, N, _), label(H, W).
fit(P, K, F, S, E, N) :- pool(P, K, F, S, E), modifier(K, F, S, H, N), located(E, H).
% ... and, said with a demonstrative word, where the speaker is ("this room": the room the speaker is in; "this
% table": the one in that room)
deictic(K, F, S) :- lexical(K, F, S), slot_ngram(K, F, S, D, 1, _), demonstrative_word(D), slot_head(K, F, S, W),
                    W != D.
fit(P, K, F, S, E, 100) :- pool(P, K, F, S, E), deictic(K, F, S), isa(U, speaker), located(U, E).
fit(P, K, F, S, E, 100) :- pool(P, K, F, S, E), deictic(K, F, S), isa(U, speaker), located(U, R), isa(R, room),
                           located(E, R), not isa(E, room).
% ... and a word of its own name said with another of its names ("the red cup": the red mug, also called "cup")
fit(P, K, F, S, E, 1) :- pool(P, K, F, S, E), lexical(K, F, S), slot_ngram(K, F, S, W, 1, 0), label_word(E, W),
                         not only_after_except(K, F, S, W).
% ... and the place a relative clause right after the words says ("put [the mug] [which is on the coffee
% table] ...": the parser's Being_located, its theme a relative word, language.lp relative_word/1)
clause_place(K, F, S, K2, RL) :- lexical(K, F, S), fills(K, F, S, Role), relative_after(K2, RT, K, Role),
                                 reading(K2, F2, _), located_pair(F2, T2, L2), slot_role(F2, T2, RT, _),
                                 slot_role(F2, L2, RL, _).
clause_modifier(K, F, S, H, N) :- clause_place(K, F, S, K2, RL), ngram(K2, RL, instruction, W, N, _), label(H, W),
                                  not clause_goal(K, _, _, _).
% (the clause's words before where the thing goes, where its last phrase is that: clause_goal/4)
clause_modifier(K, F, S, H, N) :- clause_place(K, F, S, K2, RL), clause_goal(K, _, X, B), parser_span(K2, RL, A, B),
                                  said(P, N, W), A <= P, P + N <= X, label(H, W).
fit(P, K, F, S, E, N) :- pool(P, K, F, S, E), clause_modifier(K, F, S, H, N), located(E, H).
% ... and the place a clause led by a where-word right after the words (or at their end) says ("go to [the room]
% where alice is", "bring the mug [to the room where bob is]": the room Alice is in; the clause's task, its theme
% said right after the word, says which one is meant and gets no answer, report.lp relative_clause/1), where it
% asked "Which room do you mean: ...?"
where_clause(K2, R2, K, Role) :- arg_at(K2, R2, P + 1), said(P, 1, W), where_word(W), in_or_after(K, Role, P),
                                 K2 != K, reading(K2, F2, _), frame_kind(F2, informational),
                                 located_pair(F2, T2, _), slot_role(F2, T2, R2, _).
where_of(K, F, S, K2, R2) :- lexical(K, F, S), fills(K, F, S, Role), where_clause(K2, R2, K, Role).
where_modifier(K, F, S, T, N) :- where_of(K, F, S, K2, R2), ngram(K2, R2, instruction, W, N, _), label(T, W).
% (where the one the clause's own words ground to is, a little more: "go to the table where the mug is", three mugs,
% is the kitchen table, where the mug called just "mug" is, where it asked which table)
where_modifier(K, F, S, T, N + 1) :- where_of(K, F, S, K2, R2), chosen(K2, F2), slot_role(F2, T2, R2, _),
                                     chosen_value(K2, T2, T), N = #max { N2 : ngram(K2, R2, instruction, _, N2, _) }.
fit(P, K, F, S, E, N) :- pool(P, K, F, S, E), where_modifier(K, F, S, T, N), located(T, E).
% ... which, said of a place a thing is taken from, places the thing too and outweighs where the thing's own words
% would have it ("bring me the mug from the table where the book is": the blue mug on the coffee table, where it
% took the mug on the kitchen table, the one called just "mug")
where_placed(P, K, F, S, H, N) :- located_pair(F, _, S), pool(P, K, F, S, H), where_modifier(K, F, S, X, N),
                                  located(X, H).
fit(P, K, F, S, H, 100 + N) :- where_placed(P, K, F, S, H, N).
fit(P, K, F, T, O, 100 + N) :- located_pair(F, T, S), where_placed(P, K, F, S, H, N), pool(P, K, F, T, O),
                               located(O, H).
% "go to the bathroom and open the cabinet": an earlier task of the instruction takes the robot to a room
% its words name (the latest such task), so of the individuals that fit, those in that room fit a little
% better (weight 0: any word of the slot's own that places them still decides)
goal_room_said(K, R) :- slot_ngram(K, _, goal, W, _, 1), label(R, W), isa(R, room).
% ... or takes a thing there ("bring the book to the kitchen and put it in the cabinet": templates.lp destination/2)
goal_room_said(K, R) :- destination(F, S), slot_ngram(K, F, S, W, _, 1), label(R, W), isa(R, room).
later_goal_room(K2, K) :- goal_room_said(K2, _), goal_room_said(K3, _), K2 < K3, K3 < K, task(K).
room_before(K, R) :- task(K), goal_room_said(K2, R), K2 < K, not later_goal_room(K2, K).
fit(P, K, F, S, E, 0) :- pool(P, K, F, S, E), room_before(K, R), located(E, R), not isa(E, room).
% ... and the one an earlier task of the instruction was about, said again by its words with the definite article
% ("open the bathroom door and then close the door": the bathroom door, where it asked which door), or, said
% "other", the rest ("open the bathroom door and close the other door": the bedroom door)
said_before(K, E) :- task(K), chosen_value(K2, S2, E), chosen(K2, F2), lexical(K2, F2, S2), K2 < K.
definite_said(K, F, S) :- lexical(K, F, S), slot_ngram(K, F, S, W, 1, _), definite_article(W),
                          not slot_ngram(K, F, S, O, 1, _) : other_word(O).
fit(P, K, F, S, E, 0) :- pool(P, K, F, S, E), definite_said(K, F, S), said_before(K, E).
fit(P, K, F, S, E, 0) :- pool(P, K, F, S, E), lexical(K, F, S), slot_ngram(K, F, S, O, 1, _), other_word(O),
                         not said_before(K, E), said_before(K, E2), pool(P, K, F, S, E2).
% ... and said to be the nearest ("bring me the nearest mug", language.lp nearest_word/1): those in the room the fewest
% rooms away from the robot's (domain.lp link/2), where it asked which mug
nearest_said(K, F, S) :- lexical(K, F, S), slot_ngram(K, F, S, W, 1, 0), nearest_word(W).
rooms_away(R, 0) :- nearest_said(_, _, _), robot_room(R).
rooms_away(R2, D + 1) :- rooms_away(R, D), link(R, R2), D < 20.
fewest_rooms(R, D) :- rooms_away(R, _), D = #min { D2 : rooms_away(R, D2) }.
fit(P, K, F, S, E, 90 - D) :- pool(P, K, F, S, E), nearest_said(K, F, S), located(E, R), isa(R, room),
                              fewest_rooms(R, D).
best_fit(P, K, F, S, M) :- fit(P, K, F, S, _, _), option(world_context), M = #max { N : fit(P, K, F, S, _, N) }.
% (the narrow pool unless the wide one is placed by more of the words: "the mugs on the coffee table" is the
% blue mug there, not the mug on the kitchen table, called "table" too)
placed_by(K, F, S, narrow) :- best_fit(narrow, K, F, S, M), not wide_better(K, F, S, M).
wide_better(K, F, S, M) :- best_fit(narrow, K, F, S, M), best_fit(wide, K, F, S, M2), M2 > M.
placed_by(K, F, S, wide) :- best_fit(wide, K, F, S, _), not placed_by(K, F, S, narrow).
cand(K, F, S, E) :- placed_by(K, F, S, P), best_fit(P, K, F, S, M), fit(P, K, F, S, E, M).
cand(K, F, S, E) :- ok_cand(K, F, S, E), not placed_by(K, F, S, _).
n_cand(K, F, S, N) :- ok_cand(K, F, S, _), N = #count { E : cand(K, F, S, E) }.
val(K, F, S, E) :- cand(K, F, S, E), n_cand(K, F, S, 1).
ambiguous(K, F, S) :- n_cand(K, F, S, N), N > 1, not one_to_do(K, F, S), not asked_which(K, F, S),
                      not person_somewhere(K, F, S).
% ... but any one will do of the people an indefinite word names there ("bring the mug to anyone in the kitchen", Alice
% and Bob in it): the first by name, where it asked "Which anyone do you mean: ...?"
val(K, F, S, E) :- person_somewhere(K, F, S), n_cand(K, F, S, N), N > 1, E = #min { E2 : cand(K, F, S, E2) }.
% ... unless the task is already done for all of them but one ("close the door", the bathroom door closed, the
% bedroom door open): that one (report.lp says so).  The task is tried with each in the slot and the other slots
% as the words fix them (pick/3, no task: the values the world infers from this slot's are left out, so that
% no choice waits on itself)
several(K, F, S) :- n_cand(K, F, S, N), N > 1, not universal(K, F, S), option(world_context),
                    not person_somewhere(K, F, S).
fixed_value(K, F, S, V) :- val(K, F, S, V), n_cand(K, F, S, 1).
fixed_value(K, F, S, V) :- lit_value(K, F, S, V).
fixed_value(K, F, S, V) :- lu_value(K, F, S, V).
value(pick(K, S, E), F, S, E) :- several(K, F, S), cand(K, F, S, E).
value(pick(K, S, E), F, S2, V) :- several(K, F, S), cand(K, F, S, E), fixed_value(K, F, S2, V), S2 != S.
% (what an earlier task changes is still to be done: "take the plates and bring them to the side table", the plates
% on it now)
touched(pick(K, S, E), Ky) :- several(K, F, S), cand(K, F, S, E), touched(K, Ky).
to_do_for(K, F, S, E) :- several(K, F, S), cand(K, F, S, E), not pointless(pick(K, S, E), F).
done_for(K, F, S, E) :- several(K, F, S), cand(K, F, S, E), pointless(pick(K, S, E), F).
one_to_do(K, F, S) :- several(K, F, S), done_for(K, F, S, _), #count { E : to_do_for(K, F, S, E) } = 1.
val(K, F, S, E) :- one_to_do(K, F, S), to_do_for(K, F, S, E).
% ... unless the words say every one of them ("close all the doors"): then each is meant, and the driver makes
% a task of each (report.lp each_of/3). Every one the words fit, not only those they name first ("all the
% mugs" are the red and the blue one too), of those the other words place, if they place some
universal(K, F, S) :- lexical(K, F, S), slot_ngram(K, F, S, W, 1, _), universal_word(W).
% ... or as many of them as a number says ("bring me two mugs", "close both doors": language.lp number_word/2)
% (of a head said in the plural, as a count says it: "both the red mug and the blue mug" counts nothing)
counted(K, F, S, N) :- lexical(K, F, S), slot_ngram(K, F, S, W, 1, _), number_word(W, N), plural_head(K, F, S).
% ... or as its head, of those the words after it name ("close both of the doors", "two of the mugs")
counted(K, F, S, N) :- lexical(K, F, S), main_head(K, F, S, W), number_word(W, N).
counted(K, F, S, N) :- lexical(K, F, S), main_head(K, F, S, W), partitive_count(W, G, N), slot_ngram(K, F, S, G, _, _).
universal(K, F, S) :- counted(K, F, S, _).
% ... and a head said in the plural ("bring me the mugs": its lemma a head too, not said), unless a number or
% "some" says how many, or the words as said name an individual ("the glasses" are the glasses)
plural_head(K, F, S) :- slot_head(K, F, S, W), slot_head(K, F, S, L), slot_lemma_gram(K, F, S, L), W != L,
                        not slot_lemma_gram(K, F, S, W).
plural_head(K, F, S) :- slot_head(K, F, S, W), plural_word(W).
how_many(K, F, S) :- slot_ngram(K, F, S, W, 1, _), quantity_word(W).
how_many(K, F, S) :- counted(K, F, S, _).
universal(K, F, S) :- lexical(K, F, S), plural_head(K, F, S), not how_many(K, F, S), not some_said_name(K, F, S).
% ... and where what is asked for is what is there ("what is on the table", three tables): each place the words
% fit, answered in turn, not a question which
universal(K, F, S) :- lexical(K, F, S), frame_kind(F, informational), located_pair(F, T, S), queried(K, F, T).
% ... and whether each one the words fit is in a state said right after them (or a word later), in no argument
% ("are all the doors open", the parser's Theme "the doors": report.lp state_after/4), or after the last member of a
% list the words are a member of ("are the fridge and the door closed": each of them)
own_state_after(K, F, S, V) :- rd(K, F), slot_span(K, F, S, A, B), said(P, 1, W), B <= P, P <= B + 1,
                               literal_word(state, W, V), not inside_arg(_, P), not asked_by_wh(A).
% (not a preposition a question leaves at its end, its wh-word before the words in no argument: "what is the mug
% on", the parser's Theme "the mug")
asked_by_wh(A) :- said(A, 1, _), said(Q, 1, W), Q < A, query_word(W), not inside_arg(_, Q).
state_said_after(K, F, S, V) :- own_state_after(K, F, S, V).
state_said_after(K, F, S, V) :- list_state(K, V), rd(K, F), located_pair(F, S, _), fills(K, F, S, _),
                                not end_state(K, _).
% (a member's state: said after its words, or as their last word in a question, "is the tv and [the radio off]";
% the next member's, or the one after, where it has none)
end_state(K, V) :- own_state_after(K, _, _, V).
end_state(K, V) :- rd(K, F), frame_kind(F, informational), slot_last(K, F, _, W), literal_word(state, W, V).
list_state(K, V) :- list_next(K, K2), end_state(K2, V).
list_state(K, V) :- list_next(K, K2), list_state(K2, V), not end_state(K2, _).
% ... or, the last said without one, the member's before it ("is the radio on and the tv": whether the tv is on)
list_state(K2, V) :- list_next(K, K2), end_state(K, V), not end_state(K2, _), not list_next(K2, _).
universal(K, F, S) :- lexical(K, F, S), frame_kind(F, informational), state_said_after(K, F, S, _),
                      not state_placed(K, F, S).
% ... and whether each one the words fit is in a state said as their last word ("is the door open?", two doors:
% report.lp state_asked/3 for each, not "Which door do you mean"), not where a place is or may be said ("is the
% lamp on the nightstand", "is the radio on" with "on" as where)
universal(K, F, S) :- lexical(K, F, S), frame_kind(F, informational), slot_last(K, F, S, W),
                      literal_word(state, W, _), not state_placed(K, F, S).
state_placed(K, F, S) :- located_pair(F, _, S), rd(K, F).
state_placed(K, F, T) :- located_pair(F, T, L), fills(K, F, L, _).
% ... and so for a state the parser took for the place ("if the door is open, close it", its Location "open": which
% door had been asked, and the closing said not to be done)
universal(K, F, S) :- lexical(K, F, S), frame_kind(F, informational), located_pair(F, S, L), rd(K, F),
                      lit(K, F, L, V), literal_word(state, _, V).
% ... and which of them are in a state said after them, asked by a word starting theirs ("which door is open?",
% "which doors are closed?": report.lp state_which/1 says those that are), not "Which door do you mean"
% (ambiguous/3)
asks_which(K, F, S, V) :- lexical(K, F, S), frame_kind(F, informational), which_start(K, F, S), slot_span(K, F, S, _, B),
                          said(P, 1, W), P >= B, literal_word(state, W, V), not place_led(K, P).
% (not the preposition of a phrase that names a place: "what food is [on the counter]" asks what is there, where it
% said "No food is on.")
place_led(K, P) :- arg_at(K, Role, P), named_in(K, Role, instruction).
which_start(K, F, S) :- slot_span(K, F, S, A, _), said(A, 1, Q), which_word(Q).
% (also said right before the slot's words, in no argument or as one of its own: "which mug is on the coffee table",
% the parser's Theme "mug"; "which food is in the bathroom", its Place "which" and Theme "food")
which_start(K, F, S) :- slot_span(K, F, S, A, _), said(A - 1, 1, Q), which_word(Q), not inside_longer_arg(A - 1).
inside_longer_arg(P) :- arg_span(_, A, B), said(P, 1, _), A <= P, P < B, B - A > 1.
% ... and which of them are at a place said ("what food is on the counter": each of them there, report.lp
% which_theme/1, not "Which food do you mean")
universal(K, F, S) :- lexical(K, F, S), frame_kind(F, informational), located_pair(F, S, L), fills(K, F, L, _),
                      which_start(K, F, S), not count_said_in(K, F, S).
% ... also how many of them ("how many doors are open?": report.lp count_in_state/2)
which_start(K, F, S) :- slot_span(K, F, S, A, _), said(A, 2, Q), count_question(Q).
universal(K, F, S) :- asks_which(K, F, S, _).
% (all of them at once, as what is asked: no question which, and no value needed)
waived(K, F, S) :- asks_which(K, F, S, _).
% ... also of a class named ("switch off all the devices", "go to every room"; language.lp class_word/2),
% when no individual's label holds the head: every individual of it that suits the slot, people but the
% speaker ("find all the people")
% ... and of one such head said of one ("bring the book to the person who is in the kitchen"), those of the
% class, the other words and the world choosing among them as among those a label names
class_said(K, F, S, C) :- lexical(K, F, S), not best_match(K, F, S, _), slot_ngram(K, F, S, W, 1, 1),
                          class_word(W, C).
class_said(K, F, S, C) :- lexical(K, F, S), not best_match(K, F, S, _), slot_ngram(K, F, S, W, 1, 1),
                          any_word(W), slot_ok(F, S, C).
class_said(K, F, S, person) :- person_somewhere(K, F, S), lexical(K, F, S), not best_match(K, F, S, _).
cand0(K, F, S, E) :- class_said(K, F, S, C), isa(E, C), not isa(E, speaker), not isa(E, robot).
% of every one the slot may mean (every_pool/4: those that fit, or with an exclusion those below), the ones the
% other words and the world fit best
every_pool(K, F, S, E) :- universal(K, F, S), not except_slot(K, F, S), fitting(K, F, S, E).
every_cand(K, F, S, E) :- every_pool(K, F, S, E), best_fit(wide, K, F, S, M), fit(wide, K, F, S, E, M),
                          not asked_of_every(K, F, S).
every_cand(K, F, S, E) :- every_pool(K, F, S, E), not best_fit(wide, K, F, S, _).
% ... but where every one of them is, is what a question asks, so the place said does not narrow them ("are all
% the mugs in the kitchen", "is everybody in the kitchen": each mug, each person, not only those there); how many
% there are counts those there ("how many mugs are in the kitchen"), and whether there are any is asked of
% those there ("are there any mugs in the kitchen", no word saying every one)
asked_of_every(K, F, S) :- universal(K, F, S), rd(K, F), frame_kind(F, informational), located_pair(F, S, _),
                           slot_ngram(K, F, S, W, 1, _), universal_word(W), not count_said_in(K, F, S).
count_said_in(K, F, S) :- slot_ngram(K, F, S, W, _, _), count_question(W).
every_cand(K, F, S, E) :- every_pool(K, F, S, E), asked_of_every(K, F, S).
% "all the doors except the bathroom door": what the words after an exclusion word (language.lp) name is not
% meant; of the rest, every individual the head names that suits the slot (a name the excluded words hold,
% "bathroom door", is no evidence for the others)
slot_span(K, F, S, A, B) :- fills(K, F, S, Role), role_span(K, Role, A, B).
slot_span(K, F, S, A, X) :- fills(K, F, S, Role), use(K, Role, cut(Role, X), Role), parser_span(K, Role, A, _).
% (the last word of a slot, as said or as its lemma: "the fridge [empty]", "the door [open]")
slot_last(K, F, S, W) :- slot_span(K, F, S, _, B), said(B - 1, 1, W).
except_at(K, F, S, X) :- lexical(K, F, S), slot_span(K, F, S, A, B), said(X, 1, W), exclusion_word(W),
                         A < X, X < B.
except_slot(K, F, S) :- except_at(K, F, S, _).
% (in any slot, "a mug except the red one", "the book, not the remote": a name said only after the
% exclusion word is what is not meant, so it is no match for what is; the individuals it names are no
% candidates: fitting/4)
except_first(K, F, S, X) :- except_slot(K, F, S), X = #min { X2 : except_at(K, F, S, X2) }.
said_before_except(K, F, S, W) :- except_first(K, F, S, X), slot_span(K, F, S, A, _), said(P, N, W), A <= P,
                                  P + N <= X.
only_after_except(K, F, S, W) :- except_slot(K, F, S), slot_ngram(K, F, S, W, _, _),
                                 not said_before_except(K, F, S, W).
% (by the longest names there: "the bathroom door" is not also the bedroom door, called "door" too)
excluding(K, F, S, E, P, N) :- except_at(K, F, S, X), slot_span(K, F, S, _, B), said(P, N, W), P > X,
                               P + N <= B, label(E, W).
inner_excluding(K, F, S, P, N) :- excluding(K, F, S, _, P, N), excluding(K, F, S, _, P2, N2), P2 <= P,
                                  P + N <= P2 + N2, N2 > N.
excluded(K, F, S, E) :- excluding(K, F, S, E, P, N), not inner_excluding(K, F, S, P, N).
every_except(K, F, S) :- universal(K, F, S), except_slot(K, F, S).
head_cand(K, F, S, E) :- every_except(K, F, S), slot_head(K, F, S, W), label(E, W), slot_ok(F, S, C), isa(E, C).
head_cand(K, F, S, E) :- every_except(K, F, S), class_said(K, F, S, C0), isa(E, C0), slot_ok(F, S, C), isa(E, C),
                         not isa(E, speaker), not isa(E, robot).
% (a head that names nothing, "two of the mugs but not the blue one": the names said before the exclusion)
head_cand(K, F, S, E) :- every_except(K, F, S), main_head(K, F, S, W), not label(_, W),
                         said_before_except(K, F, S, W2), label(E, W2), slot_ok(F, S, C), isa(E, C).
% (narrowed, every_cand/4 above, as the other words narrow every one: "bring me everything except the mug from the
% kitchen table")
every_pool(K, F, S, E) :- head_cand(K, F, S, E), not excluded(K, F, S, E).
n_every(K, F, S, N) :- universal(K, F, S), N = #count { E : every_cand(K, F, S, E) }.
every(K, F, S) :- n_every(K, F, S, N), N > 1.
every(K, F, S) :- n_every(K, F, S, N), N > 0, except_slot(K, F, S).   % (one left still overrides the words)
% the individuals meant: every one, or of more than a number says that many, those for which the task is
% still to be done first ("put one of the mugs on the coffee table": not the mug already there), then those
% in the robot's room, then in the order of their names (report.lp count_note/3 says which)
meant(K, F, S, E) :- every(K, F, S), every_cand(K, F, S, E), not counted(K, F, S, _).
meant(K, F, S, E) :- every(K, F, S), counted(K, F, S, N), every_cand(K, F, S, E), meant_rank(K, F, S, E, R), R < N.
meant_key(K, F, S, E, 0) :- counted(K, F, S, _), every_cand(K, F, S, E), not done_with(K, F, S, E),
                            located(E, R), robot_room(R).
meant_key(K, F, S, E, 1) :- counted(K, F, S, _), every_cand(K, F, S, E), not done_with(K, F, S, E),
                            not meant_key(K, F, S, E, 0).
meant_key(K, F, S, E, 2) :- done_with(K, F, S, E).
% (the task with that individual in the slot, the other slots as they are, would already be the case:
% pointless/2 of the templates' goal; trial/2 is no task, so no earlier task changes it and no rule takes it
% for one)
value(trial(K, E), F, S, E) :- counted(K, F, S, _), every_cand(K, F, S, E).
value(trial(K, E), F, S2, V) :- counted(K, F, S, _), every_cand(K, F, S, E), value(K, F, S2, V), S2 != S.
done_with(K, F, S, E) :- counted(K, F, S, _), every_cand(K, F, S, E), pointless(trial(K, E), F).
meant_rank(K, F, S, E, R) :- meant_key(K, F, S, E, A),
                             R = #count { E2 : meant_key(K, F, S, E2, B), (B, E2) < (A, E) }.
% a plural pronoun after such a slot, of the latest earlier task with one that suits it ("take all the mugs
% and put them in the sink"), means each of those individuals too: the driver does the tasks for one
% individual, then for the next (report.lp each_with/2)
every_ante(K, F, S, K2, F2, S2) :- pron(K, F, S, PK), pron_head(K, F, S, W), plural_pronoun(W), rd(K, F),
                                   every(K2, F2, S2), chosen(K2, F2), K2 < K, slot_kind(F2, S2, SK),
                                   pronoun_fits(PK, SK).
% ... and so does a singular one right after a condition asked of several ("if the door is closed, open it", two
% doors): each is asked in turn, and the task done for those that meet it (report.lp unmet/1 of each copy)
every_ante(K, F, S, K - 1, F2, S2) :- pron(K, F, S, PK), pron_head(K, F, S, W), not plural_pronoun(W), rd(K, F),
                                      every(K - 1, F2, S2), chosen(K - 1, F2), condition(K - 1, K),
                                      slot_kind(F2, S2, SK), pronoun_fits(PK, SK).
every_pron(K, F, S, K2, F2, S2) :- every_ante(K, F, S, K2, F2, S2),
                                   K2 = #max { K3 : every_ante(K, F, S, K3, _, _) }.
nomatch(K, F, S) :- lexical(K, F, S), not cand0(K, F, S, _), not word_fallback(F, S), not lit_fallback(K, F, S),
                    not quality_slot(K, F, S).
% words naming no individual but a literal of the kind the slot may also hold ("the bathtub is on the left side")
lit_fallback(K, F, S) :- literal_fallback(F, S, Kind), lexical(K, F, S), not cand0(K, F, S, _),
                         slot_ngram(K, F, S, W, _, _), literal_word(Kind, W, _).
lit(K, F, S, V) :- lit_fallback(K, F, S), literal_fallback(F, S, Kind), slot_ngram(K, F, S, W, _, _),
                   literal_word(Kind, W, V).
word_value(K, F, S, W) :- word_fallback(F, S), lexical(K, F, S), not cand0(K, F, S, _), main_head(K, F, S, W).
% a kind said with an indefinite article (templates.lp kind_slot/3, language.lp indefinite_article/1) of a thing
% named by words: its head is the value whatever individuals are called so ("is the mug a cup?"; "this is a
% bedroom", HuRIC's, and "this is the bedroom" name one)
kind_said(K, F, S) :- kind_slot(F, S, I), lexical(K, F, S), fills(K, F, S, Role), article_led(K, Role),
                      lexical(K, F, I).
word_value(K, F, S, W) :- kind_said(K, F, S), main_head(K, F, S, W).

% ---- values, and what the world infers (use_world_context) ----
value(K, F, S, E) :- val(K, F, S, E).
value(K, F, S, V) :- lit_value(K, F, S, V).
value(K, F, S, V) :- lu_value(K, F, S, V).
value(K, F, S, W) :- word_value(K, F, S, W).
spoken(K, F, S) :- fills(K, F, S, _), not pron(K, F, S, _), not vague(K, F, S).
spoken(K, F, S) :- resolved(K, F, S, _).
spoken(K, F, S) :- some_said(K, F, S).
absent(K, F, S) :- rd(K, F), slot(F, S), not spoken(K, F, S).

inferred(K, F, S, H) :- infer_holder(F, S, T), absent(K, F, S), value(K, F, T, O), init(hasobject(H, O)),
                        option(world_context), not touched(K, obj(O)).
% (not for a pronoun: "give it to her" with no one named before it is a question, not the speaker; nor for
% words that name no one: "bring the book to someone" asks who)
inferred(K, F, S, U) :- infer_speaker(F, S), absent(K, F, S), not pron(K, F, S, _), not vague(K, F, S),
                        isa(U, speaker), option(world_context), not goes_with(K, _), not where_is(K, F, S, _, _).
% (a list's member goes where the last one does: above)
inferred(K, F, S, V) :- goes_with(K, K2), destination(F, S), absent(K, F, S), chosen(K2, F), value(K2, F, S, V).
inferred(K, F, S, O) :- infer_held(F, S), absent(K, F, S), init(holds(O)), option(world_context).
% a thing put back: where it was when the instruction was given ("take the mug and put it back": on the kitchen
% table), if it was anywhere but in the robot's hand (language.lp return_word/1: else where is asked)
inferred(K, F, S, H) :- returned(K, F, S), absent(K, F, S), slot_kind(F, T, thing), value(K, F, T, O),
                        init(hasobject(H, O)), option(world_context), not was_at(O, _).
% ... and, said as a clause of where another thing is ("put the book where the mug is": where_clause/4, no
% past_copula/1), where that thing is, where it asked "Where should I put the book?" (and no speaker is inferred for
% it: "bring the mug where the book is" had been to the speaker and there, with no plan for both)
where_said(K, F, S, O) :- destination(F, S), absent(K, F, S), chosen(K, F), where_clause(K2, R2, K, _), lu(K2, W),
                          not past_copula(W), chosen(K2, F2), slot_role(F2, T2, R2, _), chosen_value(K2, T2, O),
                          option(world_context), not returned(K, F, S).
where_is(K, F, S, O, H) :- where_said(K, F, S, O), init(hasobject(H, O)).
% (of a person, to that person where the slot takes one: "bring the book where alice is", the clause spaCy's relative
% of "the book", had brought it to the speaker)
where_is(K, F, S, O, O) :- where_said(K, F, S, O), isa(O, person), slot_ok(F, S, person).
inferred(K, F, S, H) :- where_is(K, F, S, _, H).
% ... and where it was before the conversation's last plan moved it (the driver's was_at/2): "take the book", then
% "put it back", is on the coffee table, where it asked "Where should I put it?"; "bring me the mug", then "put it
% back", is on the kitchen table, not with the person it was brought to
inferred(K, F, S, H) :- returned(K, F, S), absent(K, F, S), slot_kind(F, T, thing), value(K, F, T, O),
                        was_at(O, H), option(world_context).
inferred(K, F, S, P) :- infer_here(F, S), absent(K, F, S), init(at_robot(P)), option(world_context),
                        not named_elsewhere(K, F, S, P).
% (not when the task's other words name a person or a thing the robot is not at: "is bob in the dining room",
% spaCy's "bob" an adjective, the Category "bob in the dining room", was answered "No, the hallway is not a bob.")
named_elsewhere(K, F, S, P) :- infer_here(F, S), init(at_robot(P)), val(K, F, S2, E), S2 != S, E != P,
                               1 { isa(E, person); isa(E, object) }.
% ... and that reading, which says something of the place the robot is at, is not what was said
error(K, F, not_here) :- named_elsewhere(K, F, S, _), absent(K, F, S).
% a required slot no words fill, when the words after the task's own (and before the next task's) that no
% argument took name just one individual suiting it: that one ("please find me [the black cushion] which is
% on the bed", the parser having tagged nothing there; the speaker's words and the tasks' verbs name none)
loose_word(P, N, E) :- said(P, N, W), label(E, W), not not_a_mention(W), not speaker_word(W),
                       not inside_arg(_, P), not inside_arg(_, P + N - 1), option(world_context).
% (by the longest names there: "go where the red mug is" names the red mug, not also the mug, called "mug")
inner_loose(P, N) :- loose_word(P, N, _), loose_word(P2, N2, _), P2 <= P, P + N <= P2 + N2, N2 > N.
% (and of those a name says, the one it is the primary name of, as for an argument's words: "go where the mug
% is" is the mug, not also the red and the blue mug, called "mug" too)
loose_primary(P, N, E) :- loose_word(P, N, E), said(P, N, W), name(E, W).
some_loose_primary(P, N) :- loose_primary(P, N, _).
loose_named(P, N, E) :- loose_primary(P, N, E).
loose_named(P, N, E) :- loose_word(P, N, E), not some_loose_primary(P, N).
loose_name(K, E) :- lu_at(K, _, Q), loose_named(P, N, E), P >= Q, lu_at(K + 1, S2, _), P + N <= S2,
                    not inner_loose(P, N).
loose_name(K, E) :- lu_at(K, _, Q), loose_named(P, N, E), P >= Q, not task(K + 1), not inner_loose(P, N).
infers(F, S) :- infer_holder(F, S, _).
infers(F, S) :- infer_speaker(F, S).
infers(F, S) :- infer_held(F, S).
infers(F, S) :- infer_here(F, S).
loose_fit(K, F, S, E) :- loose_name(K, E), rd(K, F), required(F, S), not infers(F, S), not literal(F, S, _),
                         not fills(K, F, S, _), slot_ok(F, S, C), isa(E, C).
inferred(K, F, S, E) :- loose_fit(K, F, S, E), absent(K, F, S), #count { E2 : loose_fit(K, F, S, E2) } = 1.
% ... several: which of them is asked, not what fills the slot ("go where the cup is", three mugs called "cup":
% "Which cup do you mean", report.lp loose_which/4)
loose_several(K, F, S) :- loose_fit(K, F, S, _), absent(K, F, S), #count { E : loose_fit(K, F, S, E) } > 1.
value(K, F, S, V) :- inferred(K, F, S, V).
has_value(K, F, S) :- value(K, F, S, _).
% where the theme is need not be asked when the world knows (or will tell) where it is
waived(K, F, S) :- rd(K, F), infer_holder(F, S, _), option(world_context).
waived(K, F, S) :- queried(K, F, S).
% a quality said of a thing in a question, that the world keeps no word for ("is the milk cold?", "is the door
% locked?", the parser's Item "the milk cold"): no state the robot knows (language.lp literal_word/3), no name, no
% class, nothing it can find; what it says is that it does not know (report.lp untold_asked/3), where it said where
% the milk is or "No, the hallway is not a bathroom door."
untold_state(K, F, S, W, T) :- rd(K, F), frame_kind(F, informational), fills(K, F, S, Role), use(K, Role, Src, A),
                               predicated(K, A, Src, W, T), not literal_word(_, W, _), not emptiness_word(W),
                               not label(_, W), not label_word(_, W), not class_word(W, _), not quality_word(W, _),
                               told_thing(K, F, S).
% (words that name something, or a pronoun: "is it cold", after "bring me the coke")
told_thing(K, F, S) :- names_some(K, F, S).
told_thing(K, F, S) :- pron(K, F, S, _).
% "is the bedroom door open?" read as whether something is in a category, a state among the words of one
% slot ("the bedroom door open", category_state/3, which report.lp state_asked/3 answers): it asks for the state,
% not for a category
category_state(K, S, V) :- rd(K, "Being_in_category"), S = (item; category),
                           slot_ngram(K, "Being_in_category", S, W, 1, _), literal_word(state, W, V).
waived(K, "Being_in_category", S2) :- category_state(K, S, _), stated_thing(K, S, E), init(current_state(E, _)),
                                      S2 = (item; category), S2 != S.
stated_thing(K, S, E) :- category_state(K, S, _), cand0(K, "Being_in_category", S, E).
% ... also a pronoun's ("is it open?" after "go to the fridge": "No, the fridge is not open.", not also "What kind
% of thing do you mean?")
stated_thing(K, S, E) :- category_state(K, S, _), pron(K, "Being_in_category", S, _),
                         value(K, "Being_in_category", S, E).
% a quality a name may say, asked of a thing (language.lp quality_word/2): said last, right after the thing's words
% ("is the mug red?", the parser's Item "the mug red"), or as all the words of the slot paired with the thing's ("is
% the book red?", its Category "red"; "are the mugs red?", its Location "red"), which then name no place and no kind.
% It is asked of each one the thing's words fit (report.lp quality_asked/3: "Yes, the red mug is red. No, the blue
% mug is blue. ..."), where it said "What kind of thing do you mean?" or "No, the book is not a red."
quality_pair(F, T, S) :- located_pair(F, T, S), frame_kind(F, informational).
quality_pair("Being_in_category", item, category).
quality_said(K, F, T, W) :- rd(K, F), frame_kind(F, informational), fills(K, F, T, Role), use(K, Role, Src, A),
                            predicated(K, A, Src, W, _), quality_word(W, _).
% (also where spaCy tags the quality a noun, "is the mug red": the last of the slot's words, its head or right after
% it)
quality_said(K, F, T, W) :- rd(K, F), quality_pair(F, T, _), slot_span(K, F, T, A, B), B - A > 1,
                            said(B - 1, 1, W), quality_word(W, _), quality_headed(K, F, T, B).
quality_headed(K, F, T, B) :- slot_span(K, F, T, _, B), said(B - 1, 1, W), slot_head(K, F, T, W).
quality_headed(K, F, T, B) :- slot_span(K, F, T, _, B), said(B - 2, 1, W), slot_head(K, F, T, W).
quality_slot(K, F, S) :- rd(K, F), quality_pair(F, _, S), slot_words(K, F, S, W), quality_word(W, _).
quality_said(K, F, T, W) :- quality_slot(K, F, S), quality_pair(F, T, S), slot_words(K, F, S, W), fills(K, F, T, _).
universal(K, F, T) :- quality_said(K, F, T, _), lexical(K, F, T).
waived(K, F, S) :- quality_said(K, F, T, _), quality_pair(F, T, S).
% ... or which of them have it, asked by a word before the thing's words ("which mug is red?": report.lp
% quality_asked/3 says those that have, one task for all of them), also where those words are in no argument (the
% parser's Category "red" alone: the thing's slot's first role, found here)
quality_which(K, F, T, W) :- quality_said(K, F, T, W), lexical(K, F, T), which_start(K, F, T).
quality_which(K, F, T, W) :- quality_said(K, F, T, W), lexical(K, F, T), which_found(K, Role, _, _),
                             fills(K, F, T, Role).
which_found(K, Role, P + 1, N) :- said(P, 1, Q), which_word(Q), not arg_starts(P), said(P + 1, 1, N),
                                  not arg_starts(P + 1), lu_at(K, P + 2, L), arg_at(K, R2, L), words(K, R2, _, W),
                                  quality_word(W, _), reading(K, F, _), slot_role(F, S, R2, _), quality_pair(F, T, S),
                                  slot_role(F, T, Role, 1), not given_role(K, Role).
found_role(K, Role, P, N) :- which_found(K, Role, P, N).
found_span(K, Role, P, P + 1) :- which_found(K, Role, P, _).
waived(K, F, T) :- quality_which(K, F, T, _).
asked_which(K, F, S) :- quality_which(K, F, S, _).
asked_which(K, F, S) :- asks_which(K, F, S, _).

% a verb said with nothing of its own right before a conjunction and the next task's verb ("open and close the
% fridge", "pick up and bring me the mug"): an unsaid slot of it is what the same slot of the next task's
% reading holds (not a lead-in: "go and bring me the mug" goes where the mug is first, below)
raised(K) :- lu_at(K, _, Q), said(Q, 1, W), conjunction_word(W), lu_at(K + 1, Q + 1, _), not has_role(K, _).
inferred(K, F, S, E) :- raised(K), rd(K, F), absent(K, F, S), not lead_in(F, S), top_reading(K + 1, F2),
                        val(K + 1, F2, S, E), slot_ok(F, S, C), isa(E, C).
spared(K, F, S) :- rd(K, F), instead(F, S, S2), has_value(K, F, S2).
% an unsaid lead-in slot: the next task's plan goes where that task needs to be
spared(K, F, S) :- rd(K, F), lead_in(F, S), absent(K, F, S), task(K + 1).
% ... which, when that task asks where something is, a where_word/1 right after the verb ("go where alice
% is"; "go and tell me where alice is" does not say to go there), goes there
where_at(K, Q) :- lu_at(K, _, Q).
where_at(K, Q + 1) :- lu_at(K, _, Q), said(Q, 1, M), goal_marker(M).
where_lead(K, F, S, E) :- rd(K, F), lead_in(F, S), not fills(K, F, S, _), where_at(K, X), said(X, 1, W),
                          where_word(W), rd(K + 1, F2), frame_kind(F2, informational), located_pair(F2, T, _),
                          val(K + 1, F2, T, E).
inferred(K, F, S, E) :- where_lead(K, F, S, E).
% a check asked with a query word before its verb and nothing to check ("what do you see?", the parser's Inspector
% "you" alone): what is around the robot, the room it is in (report.lp contents_asked/2), where it asked "What should
% I check?"
seen_asked(K) :- rd(K, "Inspecting"), absent(K, "Inspecting", ground), lu_at(K, Q, _), said(P, 1, W), P < Q,
                 query_word(W), not inside_arg(_, P).
inferred(K, "Inspecting", ground, R) :- seen_asked(K), robot_room(R).
missing(K, F, S) :- rd(K, F), required(F, S), not has_value(K, F, S), not waived(K, F, S), not spared(K, F, S),
                    not ambiguous(K, F, S), not nomatch(K, F, S), not type_error(K, F, S, _),
                    not loose_several(K, F, S).
incomplete(K, F) :- loose_several(K, F, _).

% ---- what is wrong with a reading ----
error(K, F, no_such(S)) :- nomatch(K, F, S).
error(K, F, wrong_kind(S, E)) :- type_error(K, F, S, _), E = #min { E2 : type_error(K, F, S, E2) }.
error(K, F, unsupported) :- rd(K, F), frame_kind(F, unsupported).
incomplete(K, F) :- missing(K, F, _).
incomplete(K, F) :- ambiguous(K, F, _).
unmet(K, F) :- goal(K, F, G), not init(G).
unmet(K, F) :- goal_not(K, F, G), init(G).
has_goal(K, F) :- goal(K, F, _).
has_goal(K, F) :- goal_not(K, F, _).
% ... unless an earlier task changes it first ("take the apple and drop it")
goal_key(K, F, Ky) :- goal(K, F, G), key(G, Ky).
goal_key(K, F, Ky) :- goal_not(K, F, G), key(G, Ky).
changed_before(K, F) :- goal_key(K, F, Ky), touched(K, Ky).
pointless(K, F) :- has_goal(K, F), not unmet(K, F), not changed_before(K, F).

% ---- the reading the world supports: the parser's frame, unless it cannot be carried out as it
% stands.  When the world rules it out (an error), the alternative the world supports best is
% taken ("put on the tv": a switch, not a placing on the tv).  When it is already the case or needs
% a question, only a complete reading the parser can hardly tell from it (at least half its weight:
% "take the mug to the kitchen table", 0.6 / 0.4) is taken, so "drop the vase" (not held: already
% the case) stays a release, and "reach the dining room" is not asked "What should I take?".  An
% unsupported frame is refused with its reason. ----
tier(K, F, 0) :- rd(K, F), not known(F).
tier(K, F, 0) :- rd(K, F), known(F), error(K, F, _), option(world_context).
tier(K, F, 1) :- rd(K, F), known(F), not error(K, F, _), pointless(K, F), option(world_context).
tier(K, F, 2) :- rd(K, F), known(F), not error(K, F, _), not pointless(K, F), incomplete(K, F), option(world_context).
tier(K, F, 3) :- rd(K, F), known(F), not error(K, F, _), not pointless(K, F), not incomplete(K, F), option(world_context).
tier(K, F, 3) :- rd(K, F), known(F), not option(world_context).
weight(K, F, W) :- rd(K, F), W = #max { W2 : reading(K, F, W2); W3 : implied(K, F, W3); 0 }.
forced(K) :- hint_frame(K, _).
best_weight(K, W) :- task(K), not forced(K), rd(K, _), W = #max { W2 : weight(K, _, W2) }.
parser_frame(K, F) :- best_weight(K, W), F = #min { F2 : weight(K, F2, W) }.
% a reading that holds only by a default the instruction did not say (the recipient of "take the salt
% box" taken to be the speaker) is kept only if no complete reading the parser can hardly tell from it
% needs none: in HuRIC "take" with no goal is Taking, with one Bringing
presumed(K, F) :- inferred(K, F, S, _), infer_speaker(F, S), not goes_with(K, _).
kept(K) :- parser_frame(K, F), tier(K, F, 3), not presumed(K, F).
kept(K) :- parser_frame(K, F), frame_kind(F, unsupported).
ruled_out(K) :- parser_frame(K, F), tier(K, F, 0).
close_reading(K, F) :- parser_frame(K, F0), weight(K, F0, W0), weight(K, F, W), F != F0, 2 * W >= W0.
% (of the alternatives the world does not rule out, none with under a quarter of the weight of the likeliest: "shut
% the fridge", not a switching, is a closing (0.21), already the case, not a releasing (0.017) the world could do)
alternative(K, F) :- ruled_out(K), not kept(K), parser_frame(K, F0), tier(K, F, T), T > 0, F != F0.
likeliest_alternative(K, M) :- alternative(K, _), M = #max { W : alternative(K, F), weight(K, F, W) }.
far_fetched(K, F) :- alternative(K, F), weight(K, F, W), likeliest_alternative(K, M), 4 * W < M.
% ... nor, where the parser's reading fails only for words that name nothing the world has, one that needs a
% question with under a quarter of its weight: that the world lacks the thing is said instead ("is john in the
% kitchen": "There is no john in this world.", where it asked "Is this task similar to moving?" of a 0.015 motion;
% "put on the tv", a placing on what cannot hold things, still verifies the switching)
far_fetched(K, F) :- alternative(K, F), tier(K, F, 2), weight(K, F, W), parser_frame(K, F0), weight(K, F0, W0),
                     4 * W < W0, error(K, F0, no_such(_)), not other_fault(K, F0).
other_fault(K, F) :- error(K, F, E), not missing_thing(E).
% ... nor a complete one that only leaves out the words the parser's reading could not ground ("take the mug to the
% garage", no garage: a taking, 0.04, that drops "to the garage", where the bringing, 0.96, says there is none); one
% that needs a question is verified and reads the words anew ("switch to the left": a turn)
far_fetched(K, F) :- alternative(K, F), tier(K, F, 3), failed_role(K, Role), not takes_role(F, Role).
% (the role of a slot the parser's reading found naming nothing, or nothing that suits it: "give the book to the man
% in the kitchen", no man, was a bringing that gave the book to the speaker)
failed_role(K, Role) :- parser_frame(K, F0), error(K, F0, no_such(S)), fills(K, F0, S, Role).
failed_role(K, Role) :- parser_frame(K, F0), error(K, F0, wrong_kind(S, _)), fills(K, F0, S, Role).
missing_thing(no_such(S)) :- error(_, _, no_such(S)).
best_alternative(K, T) :- ruled_out(K), not kept(K), parser_frame(K, F0),
                          T = #max { T2 : tier(K, F, T2), F != F0, not far_fetched(K, F) }.
reread(K, F) :- best_alternative(K, T), T > 0, tier(K, F, T), parser_frame(K, F0), F != F0, not far_fetched(K, F).
reread(K, F) :- not kept(K), tier(K, F, 3), close_reading(K, F), not presumed(K, F).
% the parser's reading is complete only by the default: a complete reading with a third of its
% weight is as close ("take my wristwatch": Bringing 0.73 / Taking 0.27)
reread(K, F) :- parser_frame(K, F0), presumed(K, F0), not kept(K), weight(K, F0, W0), tier(K, F, 3),
                weight(K, F, W), F != F0, 3 * W >= W0, not presumed(K, F).
% the goal the parser's reading was chosen for was where the thing already is: any complete reading it gave
reread(K, F) :- merged(K), not kept(K), tier(K, F, 3), reading(K, F, _), parser_frame(K, F0), F != F0,
                not presumed(K, F).
% the parser's reading moved what it cannot (world.lp carried/3) and no reading is without a fault: the reading
% that moves it, whose fault is what the robot says ("move the sofa to the kitchen": "A sofa cannot be grasped",
% not a move of the robot alone)
reread(K, F) :- best_alternative(K, 0), parser_frame(K, F0), carried(K, F0, F), tier(K, F, 0).
some_reread(K) :- reread(K, _).
reread_weight(K, W) :- some_reread(K), W = #max { W2 : reread(K, F), weight(K, F, W2) }.
chosen(K, F) :- hint_frame(K, F).
chosen(K, F) :- parser_frame(K, F), not some_reread(K).
chosen(K, F) :- reread_weight(K, W), F = #min { F2 : reread(K, F2), weight(K, F2, W) }.

chosen_value(K, S, V) :- chosen(K, F), value(K, F, S, V).
kind(K, Kd) :- chosen(K, F), frame_kind(F, Kd).
% "do not open the fridge": a task the speaker says not to do is not done (no goal, no plan, no question
% about it, report.lp), and the robot says so (declined/1)
negated(K) :- lu_at(K, P, _), said(P - 1, 1, W), negation_word(W).
% ... and one said right after a cessation word the parser took for a task of no arguments ("stop following me", not
% a switching with nothing to switch): that word is no task either
ceasing(K) :- lu(K, W), cessation_word(W), not has_role(K, _), lu_at(K, _, Q), lu_at(K + 1, Q, _).
negated(K + 1) :- ceasing(K).
negated(K) :- ceasing(K).
% ... and said alone so ("stop", "stop and come here"): the robot is to stop what it is doing, nothing to plan for it
% (report.lp says so), not a switching with nothing to switch
halting(K) :- lu(K, W), cessation_word(W), not has_role(K, _), not ceasing(K).
negated(K) :- halting(K).
act(K) :- kind(K, action), not negated(K).
% ... nor one whose condition the world does not meet (report.lp unmet/1), which is not forbidden either: the robot
% says why it does nothing, not that it was asked not to
negated(K) :- unmet(K).
declined(K) :- kind(K, action), negated(K), not ceasing(K), not halting(K), not unmet(K).
goal(K, G) :- chosen(K, F), goal(K, F, G), act(K).
goal_not(K, G) :- chosen(K, F), goal_not(K, F, G), act(K).
% what an earlier task left in a room, or the state it set, stays so during task K, unless a task up to K has a
% goal for the same thing (its key, below: one place per object, one state per thing)
stays(K, G) :- chosen(K, F), stays(K, F, G), act(K).
stay_put(K, G) :- stays(K2, G), task(K), K2 < K, not moved_again(K2, K, G).
moved_again(K2, K, G) :- stays(K2, G), key(G, Ky), goal_key(K3, Ky), K2 < K3, K3 <= K, task(K).
assumed(K, A) :- chosen(K, F), assume(K, F, A), act(K).

% ---- Algorithm 1: assumed atoms enter the initial state unless the world contradicts them ----
% functional laws: one holder per object, one place for the robot, one state per thing
key(hasobject(H, O), obj(O))      :- atom(hasobject(H, O)).
key(holds(O), obj(O))             :- atom(holds(O)).
key(at_robot(P), robot)           :- atom(at_robot(P)).
key(current_state(D, S), state(D)) :- atom(current_state(D, S)).
key(object_in(O, R), obj(O))      :- stays(_, object_in(O, R)).
% the keys of a task's goal
goal_key(K, Ky) :- goal(K, G), key(G, Ky).
goal_key(K, Ky) :- goal_not(K, G), key(G, Ky).
atom(A) :- init(A).
atom(A) :- assumed(_, A).
atom(A) :- goal(_, A).
atom(A) :- goal_not(_, A).
atom(A) :- goal(_, _, A).
atom(A) :- goal_not(_, _, A).

% a later task's assumption about something an earlier task changes is the planner's business
touched(K, Ky) :- changes(K2, Ky), task(K), K2 < K.
changes(K, Ky) :- goal_key(K, Ky).
% ... and so is the state of what an earlier task takes a thing out of or puts one into, which it may open ("bring
% me the coke and close the fridge": the fridge closed now is opened first, so closing it is still to do)
changes(K, state(C)) :- goal(K, G), key(G, obj(O)), init(hasobject(C, O)), isa(C, openable).
changes(K, state(C)) :- goal(K, hasobject(C, _)), isa(C, openable).
applies(K, A) :- assumed(K, A), key(A, Ky), not touched(K, Ky).
contradicted(K, A, B) :- applies(K, A), key(A, Ky), init(B), key(B, Ky), B != A.
contradicted(K, A) :- contradicted(K, A, _).

% with world context: the world wins
init_state(A) :- init(A), option(world_context).
init_state(A) :- applies(K, A), not contradicted(K, A), not init(A), option(world_context),
                 not assumed_clash(A).
assumed_clash(A) :- applies(K, A), applies(K2, B), A != B, key(A, Ky), key(B, Ky), K2 < K.
% static templates (the paper's baseline and Id-P0): the templates' atoms as they are
init_state(A) :- assumed(_, A), not option(world_context).
init_state(B) :- init(B), not overridden(B), not option(world_context).
overridden(B) :- init(B), assumed(_, A), key(A, Ky), key(B, Ky), A != B.
static_conflict(O) :- assumed(_, A), assumed(_, B), A != B, key(A, obj(O)), key(B, obj(O)),
                      not option(world_context).
static_conflict(O) :- assumed(_, A), assumed(_, B), A != B, key(A, state(O)), key(B, state(O)),
                      not option(world_context).

% ---- relevance: only these individuals are grounded in the actions (domain.lp) ----
mentions(hasobject(H, O), H) :- atom(hasobject(H, O)).
mentions(hasobject(H, O), O) :- atom(hasobject(H, O)).
mentions(holds(O), O) :- atom(holds(O)).
mentions(at_robot(P), P) :- atom(at_robot(P)).
mentions(current_state(D, S), D) :- atom(current_state(D, S)).
mentions(done(Kd, X), X) :- goal(_, done(Kd, X)).
task_atom(A) :- goal(_, A).
task_atom(A) :- goal_not(_, A).
atom(A) :- goal(_, _, A).
atom(A) :- goal_not(_, _, A).
task_atom(A) :- assumed(_, A).
rel(X) :- task_atom(A), mentions(A, X).
rel_obj(O) :- rel(O), isa(O, object).
rel_obj(O) :- init_state(holds(O)).
rel_target(X) :- goal(_, done(Kd, X)), Kd != turned, Kd != following, Kd != moved.
rel_direction(D) :- goal(_, done(turned, D)).
rel_heading(D) :- goal(_, done(moved, D)).
rel_place(P) :- rel(P), place(P).
rel_place(H) :- rel_obj(O), init_state(hasobject(H, O)).
rel_place(H) :- rel_target(X), init_state(hasobject(H, X)).
rel_place(R) :- isa(R, room).
rel_place(P) :- init_state(at_robot(P)).
rel_fluent(at_robot(P)) :- init_state(at_robot(P)).
rel_fluent(holds(O)) :- init_state(holds(O)).
rel_fluent(hasobject(H, O)) :- init_state(hasobject(H, O)), rel_obj(O).
rel_fluent(current_state(D, S)) :- init_state(current_state(D, S)), rel_thing(D).
