% =============================================================================
% templates.lp -- the task templates (the paper's Table of templates), one block
% per frame: what kind of frame it is, which frame elements fill which slot,
% which slots are required and which the world can infer, and the assumed
% initial atoms and goal atoms built from the slots' values.
%
%   frame_kind(Frame, action|informational|unsupported)
%   slot_role(Frame, Slot, Role, Priority)   frame element Role fills Slot (lowest priority first)
%   slot_ok(Frame, Slot, Class)              an individual of Class may fill Slot
%   slot_kind(Frame, Slot, thing|place|person)  what a pronoun in Slot may refer back to
%   literal(Frame, Slot, Kind)               Slot holds a literal (language.lp literal_word/3)
%   word_fallback(Frame, Slot)               Slot's head word is its value when it names no individual
%   kind_slot(Frame, Slot, Of)               ... and also when said with an indefinite article ("a cup") of an Of
%                                            named by words, not by a pronoun: a kind ("this is a bedroom" names one)
%   literal_fallback(Frame, Slot, Kind)      Slot holds a literal of Kind when its words name no individual
%   room_last(Frame, Slot)                   a room said with a place in it means the place ("the bathroom sink")
%   required(Frame, Slot)                    a plan needs Slot: missing -> a question
%   instead(Frame, Slot, Other)              ... unless Other has a value ("go forward": no goal needed)
%   lead_in(Frame, Slot)                     ... unless another task follows ("go and take the mug": it leads there)
%   infer_holder(Frame, Slot, Theme)         Slot is where the world has Theme (world context)
%   infer_speaker(Frame, Slot)               Slot defaults to the speaker (world context)
%   infer_held(Frame, Slot)                  Slot defaults to what the robot holds (world context)
%   infer_here(Frame, Slot)                  Slot defaults to where the robot is ("this is a kitchen")
%   located_pair(Frame, Theme, Where)        Theme is said to be at Where (Algorithm 1 checks it)
%   assume(K, Frame, Atom)                   assumed initial atom of task K read as Frame
%   goal(K, Frame, Atom) / goal_not(K, Frame, Atom)   goal state of task K read as Frame
%   held_goal(Frame, Slot)                   the goal is the robot holding Slot's thing (holds/1: one hand, so of
%                                            several things meant, which one is asked)
%   stays(K, Frame, Atom)                    what task K makes so (object_in(O, R): O left in room R; a state)
%                                            stays so while later tasks are done, unless one of them has a goal
%                                            for it (planner.lp)
%   carried_reading(Frame, Role, Other)      Role naming a carryable thing makes a Frame reading an Other one
%   accompanied_reading(Frame, Other)        a companion ("come with me") makes a Frame reading an Other one
%   escorted_reading(Frame, Role, Other, R2, To)  Role naming a person and no thing, To said ("take me to the
%                                            kitchen"), makes a Frame reading an Other one, the person its R2
%   state_reading(Frame, Role, Other)        Role's words being a state word make a Frame reading an Other one
%   particle_reading(Frame, Role, Other)     Role's words being only a word of taking out (language.lp
%                                            out_word/1), of a thing the world has inside something, make a Frame
%                                            reading an Other one
%   device_reading(Frame, Slot, Other)       Slot naming a device that cannot be opened makes a Frame reading an Other one
%   left_reading(Frame, Role, Other, R2)     Role naming a room makes a Frame reading an Other one, the room its R2
%   themeless_reading(Frame, Verb, Other)    Frame said with Verb, no Theme and only roles Other takes, is an Other
%   indefinite_reading(Frame, Role, Other, R2)  Role's head an indefinite word makes a Frame reading an Other one,
%                                            Role's words its R2
%   recut(Frame, Theme, Goal)                the world decides where Theme's words end and Goal's begin
%   cut_reading(Frame, Other)                words a cut made Goal, which Frame has no slot for, make it Other
%   destination(Frame, Slot)                 Slot says where Frame takes its theme ("bring it [to me]")
%   lead_role(Frame, "words", Role)          a phrase starting with the words is Role, whatever the parser said
%   verb_lead_role(Frame, "verb", "words", Role)  ... and so, said after a lexical unit with the verb
%   lead_swap(Frame, Role)                   ... and, where the parser gave Role to other words, those take the
%                                            phrase's own role ("in which room is the tv")
%   where_reading(Frame, Other)              a Frame task after a where-word and an auxiliary opening the
%                                            instruction ("where did i put ...") makes it an Other one
%   which_reading(Frame, Role, Other)        Role's words asking which place (language.lp which_phrase/1) make a
%                                            Frame reading an Other one
%   near_ok(Frame, Slot, Class)              Slot's words said after a nearness_marker/1 ("next to") also fit a Class
%                                            individual, which slot_ok/3 does not let Slot hold
%   kind_reading(Frame, Slot, Other)         Slot said with an indefinite article ("is the book [a mug]") makes a
%                                            Frame reading an Other one: whether something is of that kind
% value(K, Frame, Slot, V) is the slot's value (world.lp).
% A new task type: a block here, its frame in frames/catalogue.toml, its
% questions in frames/questions.toml.
% =============================================================================

% ---- Bringing(Theme, Goal, Beneficiary, Source): hasobject(source, theme) -> hasobject(goal, theme)
frame_kind("Bringing", action).
slot_role("Bringing", theme, "Theme", 1).
slot_role("Bringing", recipient, "Beneficiary", 1).
slot_role("Bringing", recipient, "Goal", 2).
destination("Bringing", recipient).
slot_role("Bringing", source, "Source", 1).
slot_ok("Bringing", theme, object).
% "bring the book near the lamp / next to the glass": anything can be where it goes
slot_ok("Bringing", recipient, (person; furniture; room; device; openable; object)).
slot_ok("Bringing", source, (furniture; person; room)).
slot_kind("Bringing", theme, thing).
slot_kind("Bringing", recipient, (person; place)).
slot_kind("Bringing", source, place).
required("Bringing", (theme; recipient; source)).
infer_holder("Bringing", source, theme).
infer_speaker("Bringing", recipient).
% the person after "to" that the parser left out ("bring the milk to alice and then go to the bedroom")
role_marker("Bringing", "Beneficiary", "to").
located_pair("Bringing", theme, source).
assume(K, "Bringing", hasobject(S, O)) :- value(K, "Bringing", theme, O), value(K, "Bringing", source, S), not isa(S, room).
goal(K, "Bringing", hasobject(G, O)) :- value(K, "Bringing", theme, O), value(K, "Bringing", recipient, G),
                                        holder_for(G).
holder_for(G) :- isa(G, furniture).
holder_for(G) :- isa(G, person).
% brought to a room or next to a device: the robot is there with it
goal(K, "Bringing", holds(O))     :- value(K, "Bringing", theme, O), value(K, "Bringing", recipient, G),
                                     not holder_for(G), place(G), not in_room_already(K, O, G, _).
goal(K, "Bringing", at_robot(G))  :- value(K, "Bringing", theme, O), value(K, "Bringing", recipient, G),
                                     not holder_for(G), place(G), not in_room_already(K, O, G, _).
% ... unless it is in that room already and no earlier task moves it: it stays where it is, nothing to do ("take
% all the mugs to the kitchen" leaves the mug on the kitchen table)
in_room_already(K, O, R, H) :- value(K, "Bringing", theme, O), value(K, "Bringing", recipient, R), isa(R, room),
                               init(hasobject(H, O)), room_of(H, R), not touched(K, obj(O)).
goal(K, "Bringing", hasobject(H, O)) :- in_room_already(K, O, _, H).
% ... and it stays in that room: a later task that needs the hand sets it down there first ("bring the mug to
% the kitchen and the book to the bedroom" leaves the mug in the kitchen, not wherever the book is fetched from)
stays(K, "Bringing", object_in(O, R)) :- value(K, "Bringing", theme, O), value(K, "Bringing", recipient, G),
                                       not holder_for(G), place(G), room_of(G, R).
% brought next to another object: where that object is
goal(K, "Bringing", hasobject(H, O)) :- value(K, "Bringing", theme, O), value(K, "Bringing", recipient, G),
                                        not place(G), init(hasobject(H, G)), O != G.

% "take the glass near the book": taken if it is near the book, brought there if not (world.lp cut_at/3)
recut("Bringing", "Theme", "Goal").
recut("Taking", "Theme", "Goal").
cut_reading("Taking", "Bringing").

% ---- Taking(Theme, Source): hasobject(source, theme) -> holds(theme)
frame_kind("Taking", action).
slot_role("Taking", theme, "Theme", 1).
slot_role("Taking", source, "Source", 1).
slot_ok("Taking", theme, object).
slot_ok("Taking", source, (furniture; person; room)).
slot_kind("Taking", theme, thing).
slot_kind("Taking", source, place).
required("Taking", (theme; source)).
infer_holder("Taking", source, theme).
located_pair("Taking", theme, source).
assume(K, "Taking", hasobject(S, O)) :- value(K, "Taking", theme, O), value(K, "Taking", source, S), not isa(S, room).
goal(K, "Taking", holds(O)) :- value(K, "Taking", theme, O).
held_goal("Taking", theme).

% ---- Placing(Theme, Goal): holds(theme) -> hasobject(goal, theme)
frame_kind("Placing", action).
slot_role("Placing", theme, "Theme", 1).
slot_role("Placing", goal, "Goal", 1).
destination("Placing", goal).
slot_ok("Placing", theme, object).
% "place the mug to the head of the table", "put it next to the glass": an object is where it goes too
slot_ok("Placing", goal, (furniture; room; object)).
slot_role("Placing", area, "Area", 1).   % "put down the newspaper": let go of it here
literal("Placing", area, area).
instead("Placing", goal, area).
room_last("Placing", goal).
slot_kind("Placing", theme, thing).
slot_kind("Placing", goal, place).
required("Placing", (theme; goal)).
infer_held("Placing", theme).   % "put it on the table", with nothing before it that "it" is: what the robot holds
assume(K, "Placing", holds(O)) :- value(K, "Placing", theme, O).
goal(K, "Placing", hasobject(G, O)) :- value(K, "Placing", theme, O), value(K, "Placing", goal, G), surface(G).
goal_not(K, "Placing", holds(O)) :- value(K, "Placing", theme, O), value(K, "Placing", area, "down"),
                                    not value(K, "Placing", goal, _).
% ... also when "down" was taken for the goal (no place is called so)
literal_fallback("Placing", goal, area).
goal_not(K, "Placing", holds(O)) :- value(K, "Placing", theme, O), value(K, "Placing", goal, "down").
% put by another object: where that object is
goal(K, "Placing", hasobject(H, O)) :- value(K, "Placing", theme, O), value(K, "Placing", goal, G),
                                       not surface(G), init(hasobject(H, G)), O != G.
% ... or by a device standing in a room on nothing ("put the book next to the tv", where it said "I cannot put things
% on the tv."): in that room, which is where the robot can set it down by it (report.lp put_by/3 says so)
near_ok("Placing", goal, device).
goal(K, "Placing", hasobject(R, O)) :- value(K, "Placing", theme, O), value(K, "Placing", goal, G),
                                       not surface(G), not init(hasobject(_, G)), in_room(G, R), isa(G, device).

% ---- Motion(Goal, Direction, Path, Theme): {} -> at_robot(goal)
frame_kind("Motion", action).
slot_role("Motion", goal, "Goal", 1).
slot_role("Motion", goal, "Path", 2).
slot_role("Motion", direction, "Direction", 1).
slot_role("Motion", direction, "Area", 2).    % "move a little bit to the right"
slot_ok("Motion", goal, (room; furniture; device; openable; person; object)).
slot_kind("Motion", goal, (place; person)).
slot_role("Motion", source, "Source", 1).   % "move away from the oven"
lead_role(("Motion"; "Bringing"; "Taking"), ("away from"; "out of"), "Source").   % "go out of the bathroom"
lead_role("Motion", ("back to"; "back here"), "Goal").   % "come back [to me]": where to, not a turn ("go back": around)
% "come back": to the speaker, "come" being towards them ("back" with it hither, language.lp hither_with/2)
verb_lead_role("Motion", "come", "back", "Goal").
slot_ok("Motion", source, (room; furniture; device; openable; person; object)).
slot_kind("Motion", source, (place; person)).
literal("Motion", direction, direction).
required("Motion", goal).
instead("Motion", goal, direction).
instead("Motion", goal, source).
lead_in("Motion", goal).
goal(K, "Motion", at_robot(G)) :- value(K, "Motion", goal, G), place(G).
% "go to the poster": to where it is
goal(K, "Motion", at_robot(H)) :- value(K, "Motion", goal, G), not place(G), init(hasobject(H, G)).
% "go forward": a move in that direction; also when the direction was taken for the goal ("go back")
goal(K, "Motion", done(moved, D)) :- value(K, "Motion", direction, D), not value(K, "Motion", goal, _).
literal_fallback("Motion", goal, direction).
goal(K, "Motion", done(moved, D)) :- value(K, "Motion", goal, D), literal_word(direction, _, D),
                                     not value(K, "Motion", direction, _).
% "move away from the oven": anywhere but there
goal_not(K, "Motion", at_robot(P)) :- value(K, "Motion", source, P), place(P), not value(K, "Motion", goal, _),
                                      not value(K, "Motion", direction, _).
goal_not(K, "Motion", at_robot(H)) :- value(K, "Motion", source, O), not place(O), init(hasobject(H, O)),
                                      not value(K, "Motion", goal, _), not value(K, "Motion", direction, _).
% ... and out of a room: by none of its places either ("go out of the bathroom", the robot at the sink)
goal_not(K, "Motion", at_robot(P)) :- value(K, "Motion", source, R), isa(R, room), in_room(P, R), place(P),
                                      not value(K, "Motion", goal, _), not value(K, "Motion", direction, _).

% caused motion: Motion's Theme is whoever moves, in HuRIC always the robot ("you"); a Theme naming a
% thing the robot can carry is moved by the robot, which is FrameNet's Bringing (an Agent moves a Theme
% to a Goal).  world.lp carried/3: the Motion reading is wrong and a Bringing one is implied.
carried_reading("Motion", "Theme", "Bringing").
% company: a person said after a companion word ("come with me", language.lp companion_word/1) is a
% Cotheme, which Motion cannot hold: the reading becomes a Cotheme (world.lp accompanied/3).
accompanied_reading("Motion", "Cotheme").
% a person taken somewhere ("take me to the kitchen", HuRIC's "can you take me to the laundry room", a
% Bringing of Theme "me"): the robot cannot carry a person, it goes there with them (world.lp escorted/3);
% "bring me", "bring me both of the mugs" (the parser's Theme "me both of the mugs") are no such thing
escorted_reading("Bringing", "Theme", "Cotheme", "Cotheme", "Goal").
% ... and the speaker said alone as the thing brought or given ("bring me", "give me", the parser's Theme "me"): who
% it is for, what asked (world.lp led/4), where it said "You are a person; I can only pick up objects."
speaker_theme_reading("Bringing", "Theme", "Beneficiary").
speaker_theme_reading("Giving", "Theme", "Recipient").
% "leave the kitchen": a room let go is a room gone out of (world.lp left_room/3); "leave the mug" stays a release
left_reading("Releasing", "Theme", "Motion", "Source").
% ... and "get out of the kitchen", the parser's Taking with only the Source, is the robot going (world.lp
% themeless/3), not a question what to take; "get the mug out of the fridge" stays a taking
themeless_reading("Taking", "get", "Motion").
% "take out the milk", the milk in the fridge: taking it out of there, not bringing it to an "out" (world.lp
% taken_out/3; HuRIC's "take out the garbage", a Bringing to Goal "out", is of a thing in no container)
particle_reading("Bringing", "Goal", "Taking").
% a state said where a thing would go ("put the tv on") switches it (world.lp switched/3)
state_reading("Placing", "Goal", "Change_operational_state").
% ... or, said of blinds or a shutter ("put the blinds all the way down"), opens or closes it
state_reading("Placing", "Goal", "Closure").
% "open the cold water": a device that cannot be opened is switched (world.lp operated/3); the Closure
% reading's element for it fills the device slot, and "open"/"close" say the state (language.lp lu_state/3)
device_reading("Closure", container, "Change_operational_state").

% ---- Arriving(Goal, Path): {} -> at_robot(goal)
frame_kind("Arriving", action).
slot_role("Arriving", goal, "Goal", 1).
slot_role("Arriving", goal, "Path", 2).
slot_ok("Arriving", goal, (room; furniture; device; openable; person; object)).
slot_kind("Arriving", goal, place).
required("Arriving", goal).
goal(K, "Arriving", at_robot(G)) :- value(K, "Arriving", goal, G), place(G).
goal(K, "Arriving", at_robot(H)) :- value(K, "Arriving", goal, G), not place(G), init(hasobject(H, G)).

% ---- Change_operational_state(Device, Operational_state): near_device(device) -> current_state(device, state)
frame_kind("Change_operational_state", action).
slot_role("Change_operational_state", device, "Device", 1).
slot_role("Change_operational_state", state, "Operational_state", 1).
% ... also read from a placing's words ("put [the tv] [on]": state_reading/3)
slot_role("Change_operational_state", device, "Theme", 2).
slot_role("Change_operational_state", device, "Containing_object", 3).  % a Closure's, switched instead
slot_role("Change_operational_state", state, "Goal", 2).
slot_ok("Change_operational_state", device, device).
slot_kind("Change_operational_state", device, (thing; place)).
literal("Change_operational_state", state, state).
required("Change_operational_state", (device; state)).
state_ok("Change_operational_state", ("on"; "off")).
assume(K, "Change_operational_state", at_robot(D)) :- value(K, "Change_operational_state", device, D), place(D).
goal(K, "Change_operational_state", current_state(D, S)) :-
    value(K, "Change_operational_state", device, D), value(K, "Change_operational_state", state, S).
stays(K, "Change_operational_state", G) :- goal(K, "Change_operational_state", G).

% ---- Closure(Containing_object, Container_portal): the lexical unit says open or closed
frame_kind("Closure", action).
slot_role("Closure", container, "Containing_object", 1).
slot_role("Closure", container, "Container_portal", 2).
slot_ok("Closure", container, openable).
slot_kind("Closure", container, (thing; place)).
literal("Closure", state, state).
% ... also read from a placing's words ("put [the blinds] [all the way down]": state_reading/3), where a
% position word says the state (language.lp portal_state)
slot_role("Closure", container, "Theme", 3).
slot_role("Closure", container, "Device", 4).  % a switching's ("shut the fridge"), closed instead
slot_role("Closure", state, "Degree", 1).  % HuRIC's element for "all the way down"
slot_role("Closure", state, "Goal", 2).
literal("Closure", state, portal_state).
required("Closure", (container; state)).
state_ok("Closure", ("open"; "closed")).
goal(K, "Closure", current_state(D, S)) :- value(K, "Closure", container, D), value(K, "Closure", state, S).
% the state asked for stays so while the later tasks are done ("close the fridge and bring me the coke": closed
% again once the coke is out; planner.lp), as a switching's does
stays(K, "Closure", G) :- goal(K, "Closure", G).

% ---- Giving(Theme, Recipient, Donor): hasobject(donor, theme) -> hasobject(recipient, theme)
frame_kind("Giving", action).
slot_role("Giving", theme, "Theme", 1).
slot_role("Giving", recipient, "Recipient", 1).
destination("Giving", recipient).
slot_role("Giving", donor, "Donor", 1).
slot_ok("Giving", theme, object).
slot_ok("Giving", recipient, person).
slot_ok("Giving", donor, (person; furniture; robot)).
slot_kind("Giving", theme, thing).
slot_kind("Giving", recipient, person).
% "give the book to the person in the kitchen", the parser's Theme "the book to the person": to whom it goes
recut("Giving", "Theme", "Recipient").
required("Giving", (theme; recipient)).
infer_speaker("Giving", recipient).
infer_held("Giving", theme).
% FrameNet's valence: the Recipient may follow "to" ("give the remote to Alice"); HuRIC says only "give
% me the remote", so the parser seldom finds it there (world.lp marked/4)
role_marker("Giving", "Recipient", "to").
located_pair("Giving", theme, donor).
assume(K, "Giving", hasobject(S, O)) :- value(K, "Giving", theme, O), value(K, "Giving", donor, S), support(S).
goal(K, "Giving", hasobject(G, O)) :- value(K, "Giving", theme, O), value(K, "Giving", recipient, G).

% ---- Releasing(Theme, Goal): holds(theme) -> hasobject(goal, theme), or the hand is empty of it
frame_kind("Releasing", action).
slot_role("Releasing", theme, "Theme", 1).
slot_role("Releasing", goal, "Goal", 1).
lead_role("Releasing", "of", "Theme").   % "let go of the pack of beer"
destination("Releasing", goal).
slot_ok("Releasing", theme, object).
slot_ok("Releasing", goal, (furniture; room; object)).
room_last("Releasing", goal).
slot_kind("Releasing", theme, thing).
slot_kind("Releasing", goal, place).
required("Releasing", theme).
infer_held("Releasing", theme).
assume(K, "Releasing", holds(O)) :- value(K, "Releasing", theme, O).
goal(K, "Releasing", hasobject(G, O)) :- value(K, "Releasing", theme, O), value(K, "Releasing", goal, G), surface(G).
goal(K, "Releasing", hasobject(H, O)) :- value(K, "Releasing", theme, O), value(K, "Releasing", goal, G),
                                         not surface(G), init(hasobject(H, G)), O != G.
goal_not(K, "Releasing", holds(O)) :- value(K, "Releasing", theme, O), not value(K, "Releasing", goal, _).

% ---- Manipulation(Entity): hasobject(_, entity) -> holds(entity)
frame_kind("Manipulation", action).
slot_role("Manipulation", theme, "Entity", 1).
slot_role("Manipulation", theme, "Theme", 2).
slot_ok("Manipulation", theme, object).
slot_kind("Manipulation", theme, thing).
required("Manipulation", theme).
goal(K, "Manipulation", holds(O)) :- value(K, "Manipulation", theme, O).

% ---- Locating(Sought_entity, Ground): {} -> done(found, sought)
frame_kind("Locating", action).
slot_role("Locating", sought, "Sought_entity", 1).
slot_role("Locating", ground, "Ground", 1).
% "search [in the corridor for the jar]": what is sought starts at "for", inside the place's words too
lead_role("Locating", "for", "Sought_entity").
recut("Locating", "Ground", "Sought_entity").
slot_ok("Locating", sought, (object; person; furniture; device; openable; room)).
slot_ok("Locating", ground, (room; furniture; device; openable; person; object)).
slot_kind("Locating", sought, (thing; person)).
slot_kind("Locating", ground, place).
required("Locating", sought).
located_pair("Locating", sought, ground).
goal(K, "Locating", done(found, X)) :- value(K, "Locating", sought, X).

% ---- Inspecting(Ground, Desired_state): {} -> done(inspected, ground)
frame_kind("Inspecting", action).
slot_role("Inspecting", ground, "Ground", 1).
slot_role("Inspecting", ground, "Unwanted_entity", 2).
slot_ok("Inspecting", ground, (room; furniture; device; openable; person; object)).
slot_kind("Inspecting", ground, (place; thing)).
required("Inspecting", ground).
goal(K, "Inspecting", done(inspected, X)) :- value(K, "Inspecting", ground, X).
% "check if the oven is off": the state to check, which the robot then reports (report.lp state_asked/3)
slot_role("Inspecting", state, "Desired_state", 1).
literal("Inspecting", state, state).

% ---- Perception_active(Phenomenon): {} -> done(seen, phenomenon)
frame_kind("Perception_active", action).
slot_role("Perception_active", phenomenon, "Phenomenon", 1).
slot_ok("Perception_active", phenomenon, (room; furniture; device; openable; person; object)).
slot_kind("Perception_active", phenomenon, (thing; place; person)).
required("Perception_active", phenomenon).
goal(K, "Perception_active", done(seen, X)) :- value(K, "Perception_active", phenomenon, X).

% ---- Cotheme(Cotheme, Goal, Manner): {} -> done(following, cotheme) [and at_robot(goal)]
frame_kind("Cotheme", action).
slot_role("Cotheme", cotheme, "Cotheme", 1).
slot_role("Cotheme", goal, "Goal", 1).
slot_ok("Cotheme", cotheme, person).
slot_ok("Cotheme", goal, (room; furniture; device; openable)).
slot_kind("Cotheme", cotheme, person).
slot_kind("Cotheme", goal, place).
required("Cotheme", cotheme).
goal(K, "Cotheme", done(following, H)) :- value(K, "Cotheme", cotheme, H).
goal(K, "Cotheme", at_robot(G)) :- value(K, "Cotheme", goal, G).

% ---- Change_direction(Direction, Angle): {} -> done(turned, direction)
frame_kind("Change_direction", action).
slot_role("Change_direction", direction, "Direction", 1).
literal("Change_direction", direction, direction).
required("Change_direction", direction).
goal(K, "Change_direction", done(turned, D)) :- value(K, "Change_direction", direction, D).

% ---- informational frames: answered from the world model (world.lp answer/3)
frame_kind("Being_located", informational).
slot_role("Being_located", theme, "Theme", 1).
slot_role("Being_located", location, "Location", 1).
slot_ok("Being_located", theme, (object; person; furniture; device; openable; room; robot)).
slot_ok("Being_located", location, (object; person; furniture; device; openable; room; robot)).
located_pair("Being_located", theme, location).
% "the fridge is on the right": a side of the speaker or the robot, not an individual
literal_fallback("Being_located", location, direction).
% "is the radio on?" as the parser often reads it (Location "on"): a state, asked about (report.lp)
literal_fallback("Being_located", location, state).
% "is the book a mug", read as where the book is (Location "a mug"): a place is not said with "a" right at its
% start (no HuRIC Location is), a kind is (world.lp kind_asked/3)
kind_reading("Being_located", location, "Being_in_category").
slot_kind("Being_located", theme, (thing; person)).
required("Being_located", theme).
% the thing asked about is the same whichever of the two the parser took "is the tv on?" for
slot_role("Being_located", theme, "Item", 2).
% ... and a category's words that name a person or a thing where the question has no item ("is bob in the dining
% room", spaCy's "bob" an adjective): where it is (world.lp named_elsewhere/4 leaves the item unsaid)
slot_role("Being_located", theme, "Category", 3).
% "which room is the sofa in" (the parser's Being_in_category, Item "which room", Category "the sofa in"): where the
% sofa is (world.lp which_asked/3); the words asking which room are the location asked for, not a thing
which_reading("Being_in_category", "Item", "Being_located").
% "is there anything on the nightstand" (the parser's Being_in_category, Category "anything on the nightstand"):
% what is on the nightstand (world.lp indefinite_said/3, asked_inside/5), not "What kind of thing do you mean?"
indefinite_reading("Being_in_category", "Category", "Being_located", "Theme").
% "where did i put the book", "where have you put the remote": where the book is, not a placing to be done
where_reading(F, "Being_located") :- frame_kind(F, action).
lead_role("Being_located", M, "Location") :- which_phrase(M).
% ... and then the thing asked about is the other phrase, whatever role the parser gave it ("what room is the tv
% in", the parser's Theme "what room" and Place "the tv"; HuRIC's one Place of the frame is no theme's)
slot_role("Being_located", theme, "Place", 4).
% ... and, with "the tv" the parser's Location ("in which room is the tv"), the two trade places
lead_swap("Being_located", "Location").

frame_kind("Being_in_category", informational).
slot_role("Being_in_category", item, "Item", 1).
slot_role("Being_in_category", category, "Category", 1).
slot_role("Being_in_category", item, "Theme", 2).
% "is alice a person", read as where something is (Location "alice", Theme "a person"): the phrase said with "a"
% is the category, the other the item
lead_role("Being_in_category", A, "Category") :- indefinite_article(A).
slot_role("Being_in_category", item, "Location", 3).
% the category is an individual ("this is the bedroom") or, naming none, words ("is the mug an object?")
slot_ok("Being_in_category", item, (object; person; furniture; device; openable; room)).
slot_ok("Being_in_category", category, (object; person; furniture; device; openable; room)).
word_fallback("Being_in_category", category).
% "is the mug a cup?": a category said with "a" is a kind, though an individual is called so too; of "this"
% (HuRIC's "this is a bedroom", the robot told where it is) it is the individual
kind_slot("Being_in_category", category, item).
slot_kind("Being_in_category", item, (thing; person)).
required("Being_in_category", (item; category)).
infer_here("Being_in_category", item).

% ---- frames the robot understands but cannot act on (the reason is in frames/catalogue.toml)
frame_kind("Attaching", unsupported).
