% =============================================================================
% language.lp -- the words the grounding rules need to know (English).
% Words are lower-cased strings; the driver gives each argument's lower-cased
% word n-grams and head (see world.lp), never program text.
% =============================================================================

% Pronouns and elliptic references, with the kind of antecedent they take. ("one", "ones" after a noun of
% the same role are read as that noun by the driver: [anaphora] of frames/catalogue.toml.)
pronoun("it", thing).    pronoun("them", thing).   pronoun("one", thing).
pronoun("this", thing).  pronoun("that", thing).   pronoun("these", thing).
pronoun("those", thing). pronoun("its", thing).    pronoun("ones", thing).
pronoun("they", thing).  pronoun("which", thing).  pronoun("some", thing).
pronoun("there", place). pronoun("thither", place). pronoun("where", place).
pronoun("him", person).  pronoun("her", person).
% subject forms too ("keep the same pace as he has"): a person word for the companion rule and the
% dialogue's person evidence (tcar_asp/dialogue/evidence.py Persons), an antecedent kind for coreference
pronoun("he", person).   pronoun("she", person).

% Words that start a relative clause ("the mug [that is on the table]"): a question said that way after a
% thing says which thing is meant, and asks nothing (report.lp relative_clause/1).
relative_word("which"). relative_word("that"). relative_word("who").
% ... also the one that is its own antecedent ("bring the book to [whoever is in the kitchen]"), an indefinite word for
% a person too (below, and world.lp person_somewhere/3)
relative_word("whoever"). own_antecedent("whoever").

% The indefinite articles: a category said with one is a kind ("is the mug a cup?", world.lp kind_said/3).
indefinite_article("a"). indefinite_article("an").
% ... and the definite one, and the word for the one not meant before: a definite description of a thing an earlier
% task of the instruction was about is that thing, "other" one of the rest (world.lp said_before/2)
definite_article("the").
other_word("other").

% Words that name no particular thing and refer to none said before ("bring me something"): the slot is
% asked about as if unsaid (world.lp vague/3).
indefinite_word("something"). indefinite_word("anything"). indefinite_word("somebody").
indefinite_word("someone").   indefinite_word("anybody").  indefinite_word("anyone").
indefinite_word("whoever").  % (one that starts a clause saying who: relative_word/1)

% Words that say how much, not which thing ("move a little bit to the right", "a couple"): said in a slot
% for a thing or a place, they name none of it, and the slot is as if unsaid (world.lp vague/3).
measure_word("bit"). measure_word("little"). measure_word("while"). measure_word("couple").
% ... and words for the whole home, said where something is or goes ("how many people are in the house"): where the
% world names no individual so, they say no more than that it is somewhere here, as if unsaid (world.lp vague/3)
everywhere_word("house"). everywhere_word("home"). everywhere_word("apartment"). everywhere_word("flat").
% ... and words saying a thing goes off, not where to ("put the mug away", "go out"): as all of where it goes, the
% slot is as if unsaid and where is asked (world.lp vague/3), where it said "There is no away in this world."
off_word("away"). off_word("out").
% ... and, as all of where a thing goes, a word for where it was ("put the milk back"): where the thing was when the
% instruction was given (world.lp returned/3), which the world does not keep of a thing the robot held already, whose
% place is then asked as if unsaid ("bring the book back" is to the speaker, hither_with/2)
return_word("back").
% ... and the copula of a clause saying so ("put the book where it was")
past_copula("was"). past_copula("were").
% ... and units of length ("go forward two meters": the robot's moves have no length, so a move that way)
measure_word("meter"). measure_word("meters"). measure_word("metre"). measure_word("metres").
measure_word("step").  measure_word("steps").  measure_word("foot").  measure_word("feet").

% Words that say every one of a kind ("close all the doors", "switch off every lamp"): said in a slot whose
% words fit several individuals, they mean each of them, one task each (world.lp every/3).
universal_word("all"). universal_word("every"). universal_word("each"). universal_word("everything").
% ... and those that say every person ("where is everybody": each one's place), a class word too (class_word/2)
universal_word("everybody"). universal_word("everyone").
class_word("everybody", person). class_word("everyone", person).
% Words that say how many ("bring me two mugs", "close both doors"): that many of those the words fit, one
% task each; the robot chooses which if the world has more, and says so (world.lp counted/4, report.lp
% count_note/3). "one" is not among them: "the red one" is no count. The robot says a count in its
% count_word (a digit past them).
count_word("two", 2).  count_word("three", 3). count_word("four", 4). count_word("five", 5).
count_word("six", 6).  count_word("seven", 7). count_word("eight", 8). count_word("nine", 9).
count_word("ten", 10).
number_word(W, N) :- count_word(W, N).
number_word("both", 2).
% ... and any numeral said above one ("bring me 12 cups": numeral/2 from the driver)
number_word(W, N) :- numeral(W, N), N > 1.
% "one" counts only as the head of the words it is one of ("put one of the mugs in the sink": any one of them,
% world.lp counted/4), not as a noun's stand-in ("the red one")
partitive_count("one", "one of", 1).
% "both of them", like "all of them", refers as "them" does (world.lp pron_head/4).
pair_word("both").
% Words that ask how many there are ("how many mugs are there?": report.lp count_answer/3).
count_question("how many").
% A head said in the plural means every one the words fit too ("bring me the mugs"), unless a number or
% these say how many.
quantity_word("some"). quantity_word("few"). quantity_word("several"). quantity_word("couple").
% ... and the pronouns that take all of them up again ("take all the mugs and put them in the sink": each
% mug put there, world.lp every_pron/6).
plural_pronoun("them"). plural_pronoun("they"). plural_pronoun("these"). plural_pronoun("those").
% Words that point at what is where the speaker is, said with a noun ("what is in this room": the speaker's room,
% world.lp deictic/3, not every room)
demonstrative_word("this"). demonstrative_word("these").
% ... and words after which such a slot, or any, says what is not meant ("all the doors except the bathroom
% door", "bring me the book, not the remote"; the parser keeps a list after them in the argument: the same
% words are `exclusions` in frames/catalogue.toml).
exclusion_word("except"). exclusion_word("but"). exclusion_word("not").

% Words that, right before a task's verb, say not to do it ("do not open the fridge", "don't", "never"):
% world.lp negated/1.
negation_word("not"). negation_word("n't"). negation_word("nt"). negation_word("never").
% ... and verbs that, said alone as a task right before another task's verb, say to stop doing it ("stop following
% me": world.lp ceasing/1), no task of their own
cessation_word("stop").
% Words that say which of the things the words fit is meant by how far it is from the robot ("bring me the nearest
% mug": the one in the room the fewest rooms away, world.lp nearest_said/3)
nearest_word("nearest"). nearest_word("closest").

% Words that ask for what fills a slot ("what is on the kitchen table?"): in an informational frame the
% slot is the question, not a thing to find (world.lp queried/3, report.lp contents_asked/2).
query_word("what"). query_word("who").
% ... and what they ask for: "who" asks for people, "what" for things (report.lp people_asked/1).
query_kind("what", thing). query_kind("who", person).
% ... as the indefinite words that ask so ("is there anyone in the kitchen": world.lp asked_inside/5) do
query_kind("somebody", person). query_kind("someone", person). query_kind("anybody", person).
query_kind("anyone", person). query_kind("whoever", person).
% ... and the words that ask which place something is in or on ("which room is the sofa in?"): where it is
% (templates.lp lead_role/3 and which_reading/3 of Being_located, world.lp queried/3)
which_phrase("which room"). which_phrase("what room").
% ... and the words that, starting a thing's words with a state said after them, ask which of those things are
% in that state ("which door is open?": world.lp asks_which/4, report.lp state_which/1)
which_word("which"). which_word("what").
% ... and the word that, said after a place, asks whether anything is there ("is the fridge empty?": world.lp
% ends_empty/3, report.lp empty_asked/2)
emptiness_word("empty").
% ... and the words for a quality a name may say ("the red mug": the world keeps qualities in names only), each with
% its dimension: a thing named with one word of a dimension has none of the others ("is the blue mug red?": "No, the
% blue mug is blue."), one named with none is not known to have any ("is the book red?": world.lp quality_said/4,
% report.lp quality_asked/3); and the words that ask for a dimension ("what colour is the mug?")
quality_word(W, colour) :- W = ("red"; "blue"; "green"; "yellow"; "black"; "white"; "brown"; "grey"; "gray";
                                "orange"; "pink"; "purple").
dimension_word("colour", colour). dimension_word("color", colour).
% ... and the word that, after a motion's verb and before a task asking where something is, says the motion
% goes there ("go where alice is", "come to where the mug is": world.lp where_lead/4).
where_word("where").
% ... and, opening the instruction with an auxiliary after it, asks where the theme of the task said next is
% ("where did i put the book": templates.lp where_reading/2, world.lp where_asked/3)
question_aux("did"). question_aux("have"). question_aux("has"). question_aux("had").

% Function words that are also some thing's name ("can you ...", a can of coke): never an antecedent
% said outside the tasks' arguments (world.lp mention/3).
function_word("can").   function_word("could").  function_word("will").  function_word("would").
function_word("may").   function_word("might").  function_word("must").  function_word("should").
function_word("please").

% Words for the part of a thing that opens, said after its name ("the fridge door": that thing, world.lp portal_of/4).
portal_word("door"). portal_word("lid"). portal_word("hatch").
% Words for a portion of a thing, said before "of" and the thing's name ("bring me a glass of milk"): the thing, not a
% glass the word alone names (world.lp portion_of/4); with no thing so named, the word's own ("bring me a glass of
% wine": a glass), and so where a thing the word names is held where the thing is (a bottle beside its water).
portion_word("glass"). portion_word("cup"). portion_word("mug"). portion_word("bottle"). portion_word("can").
portion_word("pack"). portion_word("packet"). portion_word("box"). portion_word("carton"). portion_word("jar").
portion_word("bowl"). portion_word("piece"). portion_word("slice"). portion_word("bit").
of_word("of").

% Words that join two members of a list or two tasks ("open and close the fridge": world.lp raised/1; the same
% words are `conjunctions` in frames/catalogue.toml).
conjunction_word("and").
% ... and the word that offers a choice ("is the fridge open or closed": report.lp state_which/1 of a choice of states)
choice_word("or").

% Prepositions whose object, a person, goes along with the one who moves ("come with me": HuRIC's
% Cotheme; world.lp companion/3).
companion_word("with").

% Prepositions that say where a thing goes, never where it is ("take the mug to the kitchen"; world.lp
% phrase_false/3).
goal_marker("to"). goal_marker("into"). goal_marker("onto"). goal_marker("towards"). goal_marker("toward").
% Prepositions that say where a thing is (or, after a theme, may say where it goes): the phrases world.lp
% tests against the world ("for me", "of the house" are never tested).
place_marker("on"). place_marker("in"). place_marker("at"). place_marker("near"). place_marker("next to").
place_marker("close to"). place_marker("beside"). place_marker("by"). place_marker("under").
place_marker("underneath"). place_marker("below"). place_marker("beneath"). place_marker("above").
place_marker("over"). place_marker("inside"). place_marker("behind"). place_marker("between").
% ... of them, those that say only near what ("put the book next to the tv": world.lp near_said/3, templates.lp
% near_ok/3), not on or in it
nearness_marker("near"). nearness_marker("next to"). nearness_marker("close to"). nearness_marker("beside").
nearness_marker("by"). nearness_marker("behind"). nearness_marker("in front of").
% Of those, the ones that put a thing in, on or at a place, as the world's own facts do (tcar:at, tcar:inRoom): a
% place said with one of them that the world contradicts is corrected (report.lp wrong_said/5).
within_marker("on"). within_marker("in"). within_marker("at"). within_marker("inside").
% ... and those that put a thing inside another ("put the book in the oven": report.lp inside_goal/3 says "I cannot
% put things in the oven.", not "on")
inside_marker("in"). inside_marker("inside"). inside_marker("into").

% Verbs that stand for the task said before them, not for one of their own ("follow that person and do it
% slowly"): said as a command alongside the tasks, they are no task left out (report.lp unattended_after/2).
pro_verb("do").

% Words for the speaker (the world labels the speaker "me" as well).
speaker_word("me").  speaker_word("i").  speaker_word("myself").
speaker_word("us").  speaker_word("my").  speaker_word("here").
% Words for the robot itself, as the person addresses it ("where are you?"). They name the robot only
% in a slot that can hold it (templates.lp slot_ok/3 with class robot; world.lp robot_slot/3): "can you
% bring it" leaves "you" to the parser's Agent, which fills no slot.
addressee_word("you").  addressee_word("yourself").
% ... and a part of it said with the addressee's possessive ("what is in your hand?", "is the book in your
% gripper?"): the robot, as what holds a thing (world.lp robot_slot/3, report.lp content/2).
robot_part_word("hand").    robot_part_word("hands").    robot_part_word("gripper").
robot_part_word("grippers"). robot_part_word("arm").     robot_part_word("arms").
addressee_possessive("your").
% Adverbs that, said alone where someone or something goes, mean to the speaker, as "here" does ("bring
% over the gray folder", "come over": HuRIC's Area), though they name no person (world.lp speaker_slot/3).
hither_word("over").
% ... and an adverb that, said alone where someone goes from, means from the speaker ("go away", the parser's Source
% "away": away from the speaker, where it said "There is no away in this world.")
thence_word("away").
% ... and, said with one of these verbs, "back" ("come back", templates.lp verb_lead_role/4; "bring the book back"),
% not with others ("go back": around, whether a direction or a goal)
hither_with("come", "back").  hither_with("bring", "back").
% Said alone where a thing goes, out of what holds it ("take out the milk": templates.lp particle_reading/3).
out_word("out").

% Literal arguments: words -> the value they stand for, per kind of slot.
literal_word(state, "on", "on").          literal_word(state, "off", "off").
literal_word(state, "open", "open").      literal_word(state, "closed", "closed").
literal_word(state, "close", "closed").   literal_word(state, "down", "off").
literal_word(state, "up", "on").
literal_word(direction, "left", "left").  literal_word(direction, "right", "right").
literal_word(direction, "around", "around"). literal_word(direction, "back", "around").
literal_word(direction, "backwards", "around"). literal_word(direction, "round", "around").
literal_word(direction, "forward", "forward").  literal_word(direction, "forwards", "forward").
literal_word(direction, "ahead", "forward").    literal_word(direction, "straight", "forward").
literal_word(direction, "backward", "around").
literal_word(area, "down", "down").
% where blinds or a shutter are, said of them: their state ("put the blinds down")
literal_word(portal_state, "down", "closed"). literal_word(portal_state, "up", "open").

% Lexical units that say which state a task sets (Closure: "open"/"close").
lu_state("Closure", "open", "open").
lu_state("Closure", "close", "closed").
lu_state("Closure", "shut", "closed").
lu_state("Closure", "lower", "closed").
lu_state("Change_operational_state", "activate", "on").
% a tap, and the water it lets run, is opened and closed ("open the cold water")
lu_state("Change_operational_state", "open", "on"). lu_state("Change_operational_state", "close", "off").
lu_state("Change_operational_state", "start", "on").
lu_state("Change_operational_state", "restart", "on").
lu_state("Change_operational_state", "deactivate", "off").
lu_state("Change_operational_state", "stop", "off").
lu_state("Change_operational_state", "shut", "off").

% Kinds of slot a pronoun kind can stand for.
pronoun_fits(thing, thing).
pronoun_fits(place, place).
pronoun_fits(thing, place).   % "put the keys in the fridge and close it"
pronoun_fits(person, person).

% Words that name a class of the world vocabulary ("is the mug an object?").
class_word("object", object).    class_word("thing", object).   class_word("device", device).
class_word("furniture", furniture). class_word("room", room).    class_word("person", person).
class_word("container", container). class_word("robot", robot).
class_word("people", person).   % spaCy gives "people" no other lemma
% Plurals whose lemma is the word itself, so no other head says it is one ("how many people are there": world.lp
% plural_head/3)
plural_word("people").
% ... and the word for one of them ("There is one person.": report.lp count_answer/3)
singular_of("people", "person").
% Words for whatever suits the slot they are said in (world.lp class_said/4): "take everything from the kitchen
% table" is every object there, "switch off everything in the living room" every device there.
any_word("everything").
