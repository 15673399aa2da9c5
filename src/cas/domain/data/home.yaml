# The Task Traces home (Porfirio et al. 2023) as used by the paper "Bootstrapping Human-Like Planning
# via LLMs". Entities: the 24 of the paper's entity-inference prompt, plus the rooms, furniture, items,
# persons and stories of the Task Traces interface vocabulary, plus what the paper's examples need
# (phone, broom) and the person giving the command (user). Actions: the 17 Task Traces primitives.
# yaml-language-server: $schema=domain.schema.json
name: home
description: A household robot in the Task Traces home, with the 17 Task Traces action primitives.
# `--model default` here: SmolLM2 with the LoRA adapter fine-tuned on this CPU to edit the nearest home
# program (VirtualHome programs mapped into the home, and the maintainer-written home-examples pool), which
# it retrieves from the same pool; three edits, of the three nearest programs, and the one most like the
# other two and the three programs it edited is kept (minimum Bayes risk), an edit whose speech repeats
# the command, or that leaves a thing where the command says it comes from, counting against it; a step
# whose opposite the command plainly asks for is turned round, one it forbids taken out, a clause the
# chosen edit leaves out translated on its own, and the clauses' steps put in the order they happen.
# Chosen on development splits, docs/pipeline-settings.md.
default_model: smollm2+adapter=smollm2-home-edit+mode=edit+examples=virtualhome-home@train,home-examples+candidates=3+verifiers=consensus=1,neighbours=1,speech=1,sources=1+settle=on+opposites=on+clauses=on
plan_style: key_steps   # people write the key steps and leave the obvious ones out

types:
  location: null
  room: location
  furniture: location
  appliance: location
  vehicle: location
  item: null
  person: null
  story: null

entities:
  room:
    - kitchen
    - living_room
    - {name: bedroom, aliases: [roommate's room, roommates room]}
    - {name: master_bedroom, aliases: [my bedroom, main bedroom]}
    - {name: bathroom, aliases: [restroom, toilet]}
    - {name: hallway, aliases: [hall, corridor]}
    - {name: entrance, aliases: [entryway, foyer]}
    - garage
  furniture:
    - master_bedroom_lamp
    - bedside_table
    - desk
    - bedroom_lamp
    - {name: kitchen_cabinets, aliases: [kitchen cabinet, cupboard, cupboards]}
    - {name: countertop, aliases: [counter, kitchen counter]}
    - {name: back_door, aliases: [backdoor]}
    - {name: table, aliases: [dining table, kitchen table]}
    - {name: living_room_lamp, aliases: [lamp, light, lights]}
    - coffee_table
    - {name: front_door, aliases: [door]}
    - {name: living_room_cabinets, aliases: [living room cabinet]}
    - {name: end_table, aliases: [side table]}
    - vanity
    - {name: clock, aliases: [alarm, alarm clock]}
  appliance:
    - {name: refrigerator, aliases: [fridge, refridgerator, fridge door, refrigerator door]}
    - {name: vacuum, aliases: [vacuum cleaner, hoover]}
  vehicle:
    - car
  item:
    - {name: phone, aliases: [telephone, cell phone, cellphone, call]}
    - broom
    - basketball
    - {name: clean_dishes, aliases: [dishes, plates]}
    - groceries
    - {name: keys, aliases: [key, car keys]}
    - {name: mail, aliases: [letters, post, package]}
    - {name: rag, aliases: [cloth, duster]}
    - rubber_duck
    - toy_elephant
    - apple
    - banana
    - cake
    - candy
    - {name: carrots, aliases: [carrot]}
    - chips
    - crackers
    - leftovers
    - pie
    - popcorn
    - {name: soda, aliases: [drink, coke, pop]}
    - {name: water, aliases: [glass of water]}
  person:
    - {name: user, aliases: [me, myself]}
    - friend
    - {name: guest_1, aliases: [guest, guests, visitor, visitors]}
    - guest_2
    - guest_3
    - guest_4
    - guest_5
    - guest_6
    - nephew
    - {name: roommate, aliases: [flatmate, housemate]}
    - roommate_1
    - roommate_2
  story:
    - cinderella
    - great_expectations
    - hamlet
    - lord_of_the_rings
    - paddington
    - snow_white
    - three_little_pigs

# Keywords map the verbs of raw model output (VirtualHome's Walk, Grab, PutObjBack..., or free verbs)
# onto these actions. Where a verb is the keyword of several actions, post-processing picks the one
# whose parameter types fit the arguments most narrowly (Walk(roommate) -> approach, Walk(kitchen) -> move_to).
# kind: the editor's palette category of each action (`wait` has none: it goes under `other`);
# kinds: the categories' order in the palette.
kinds: [moving, handling, devices, talking, cleaning]
actions:
  move_to:
    description: move to a location
    kind: moving
    role: navigation
    params: [{name: destination, types: [any]}]
    keywords: [walk, go, move, run, enter, head, travel, navigate, return, come, leave, crawl, walk to, go to]
  approach:
    description: approach a person
    kind: moving
    role: navigation
    params: [{name: person, types: [person]}]
    keywords: [approach, walk, go, move, come, meet, visit, run, walk to, go to]
  find:
    description: search for an object, place or person
    kind: moving
    role: navigation
    params: [{name: object, types: [any]}]
    keywords: [find, search, look for, locate, seek, check, find out, identify]
  grab:
    description: grab an object
    kind: handling
    params: [{name: object, types: [item]}]
    keywords: [grab, pick, pick up, take, get, fetch, hold, collect, retrieve, lift]
  place:
    description: place an object somewhere
    kind: handling
    params: [{name: object, types: [item]}, {name: destination, types: [location]}]
    keywords: [place, put, put back, put obj back, putback, putobjback, put down, set, set down, drop, store, leave, put on, put in]
  deliver:
    description: deliver an object to a location or to a person
    kind: handling
    params: [{name: object, types: [item]}, {name: location, types: [any]}]
    keywords: [deliver, bring, give, hand, hand over, carry, serve, pass, offer, take to, bring to]
  receive:
    description: receive an object from someone
    kind: handling
    params: [{name: object, types: [item]}]
    keywords: [receive, accept, take from, get from]
  open:
    description: open a container or a door
    kind: handling
    params: [{name: container, types: [location, item]}]
    keywords: [open, unlock, uncover, unwrap]
  close:
    description: close a container or a door
    kind: handling
    params: [{name: container, types: [location, item]}]
    keywords: [close, shut, lock, cover]
  activate:
    description: turn a device on
    kind: devices
    params: [{name: device, types: [furniture, appliance, item]}]
    keywords: [activate, switch on, switchon, turn on, power on, start, plug in, plugin, light, set off, ring]
  deactivate:
    description: turn a device off
    kind: devices
    params: [{name: device, types: [furniture, appliance, item]}]
    keywords: [deactivate, switch off, switchoff, turn off, power off, stop, plug out, plugout, silence]
  say:
    description: say something
    kind: talking
    params: [{name: speech, types: [text]}]
    keywords: [say, talk, speak, tell, announce, inform, notify, shout, call, greet, remind, answer, reply, sing, text]
  ask:
    description: ask a question
    kind: talking
    params: [{name: question, types: [text]}]
    keywords: [ask, question, inquire, query, request]
  tell:
    description: tell a story
    kind: talking
    params: [{name: story, types: [story]}]
    keywords: [tell, read, narrate, recite, tell story]
  vacuum:
    description: clean a floor by vacuuming it
    kind: cleaning
    params: [{name: area, types: [room]}]
    keywords: [vacuum, sweep, hoover, clean floor, mop]
  wipe:
    description: clean a surface by wiping it
    kind: cleaning
    params: [{name: surface, types: [furniture]}]
    keywords: [wipe, scrub, clean, dust, polish, wash, rinse]
  wait:
    description: wait for something to happen
    params: []
    keywords: [wait, pause, sleep, stand up, standup, sit, watch, laugh]
    extraneous: true

# Worked examples for few-shot prompts: the pipeline shows the model the ones most similar to the
# command (retrieval), so cover every action. Written by the project's maintainers; kept out of the
# home reference set so that evaluation never grades an example the prompt showed (a test checks).
examples:
  - command: Bring me a soda from the kitchen.
    actions: 'move_to(kitchen) grab(soda) deliver(soda, user)'
  - command: Go get the mail and leave it on the table.
    actions: 'move_to(entrance) grab(mail) place(mail, table)'
  - command: Turn on the lamp in the living room and welcome the guests.
    actions: 'activate(living_room_lamp) approach(guest_1) say("Welcome!")'
  - command: Switch off the master bedroom lamp.
    actions: 'move_to(master_bedroom) deactivate(master_bedroom_lamp)'
  - command: Vacuum the hallway.
    actions: 'vacuum(hallway)'
  - command: Clean the dining table with a rag.
    actions: 'grab(rag) wipe(table)'
  - command: Ask your friend whether they want something to drink.
    actions: 'approach(friend) ask("Would you like something to drink?")'
  - command: Read Hamlet to my nephew.
    actions: 'approach(nephew) tell(hamlet)'
  - command: Close the kitchen cabinets.
    actions: 'close(kitchen_cabinets)'
  - command: Take the keys from your roommate and put them on the end table.
    actions: 'approach(roommate) receive(keys) place(keys, end_table)'
  - command: Look for the rubber duck in the bathroom.
    actions: 'move_to(bathroom) find(rubber_duck)'
  - command: Let the guest in through the back door and say goodbye to your friend.
    actions: 'open(back_door) approach(friend) say("Goodbye!")'
  - command: Put the leftovers in the fridge.
    actions: 'grab(leftovers) open(refrigerator) place(leftovers, refrigerator) close(refrigerator)'
  - command: Tell everyone that dinner is ready.
    actions: 'move_to(living_room) say("Dinner is ready!")'
  - command: Set off the alarm clock in the bedroom.
    actions: 'move_to(bedroom) activate(clock)'
  - command: Check the garage for the basketball and bring it to the living room.
    actions: 'move_to(garage) find(basketball) grab(basketball) deliver(basketball, living_room)'

# PDDL semantics for the final-state measure (cas.evaluate): what each action needs and does is in
# home.pddl; here is where everything is at the start (facts over home.pddl's predicates).
pddl:
  domain: home.pddl
  init:
    - robot_at hallway
    - is_on clock            # the alarm is ringing (Task Traces' alarm scenario)
    # furniture and appliances by room (static)
    - in_room master_bedroom_lamp master_bedroom
    - in_room bedside_table master_bedroom
    - in_room vanity master_bedroom
    - in_room clock master_bedroom
    - in_room desk bedroom
    - in_room bedroom_lamp bedroom
    - in_room kitchen_cabinets kitchen
    - in_room countertop kitchen
    - in_room back_door kitchen
    - in_room table kitchen
    - in_room refrigerator kitchen
    - in_room living_room_lamp living_room
    - in_room coffee_table living_room
    - in_room living_room_cabinets living_room
    - in_room end_table living_room
    - in_room front_door entrance
    - in_room vacuum hallway
    - in_room car garage
    # what opens and what switches (static)
    - openable refrigerator
    - openable kitchen_cabinets
    - openable living_room_cabinets
    - openable front_door
    - openable back_door
    - openable car
    - switchable master_bedroom_lamp
    - switchable bedroom_lamp
    - switchable living_room_lamp
    - switchable vacuum
    - switchable clock
    - switchable phone
    # where the items are
    - item_at phone coffee_table
    - item_at broom garage
    - item_at basketball garage
    - item_at clean_dishes countertop
    - item_at groceries car
    - item_at keys end_table
    - item_at mail entrance
    - item_at rag kitchen_cabinets
    - item_at rubber_duck bathroom
    - item_at toy_elephant bedroom
    - item_at apple countertop
    - item_at banana countertop
    - item_at cake refrigerator
    - item_at candy living_room_cabinets
    - item_at carrots refrigerator
    - item_at chips kitchen_cabinets
    - item_at crackers kitchen_cabinets
    - item_at leftovers refrigerator
    - item_at pie refrigerator
    - item_at popcorn kitchen_cabinets
    - item_at soda refrigerator
    - item_at water refrigerator

# How the editor's checks and its step-through view say things in plain words (docs/domain-format.md,
# "Phrases"): a type as what its entities are, each PDDL predicate as a present-tense sentence (in the
# order the step-through view lists the facts: where the robot is and what it holds first).
phrases:
  types:
    location: a place
    room: a room
    furniture: a piece of furniture
    appliance: an appliance
    vehicle: a vehicle
    item: something the robot can pick up
    person: a person
    story: a story
  facts:
    robot_at: the robot is at {1}
    holding: the robot is holding {1}
    is_open: '{1} is open'
    is_on: '{1} is on'
    has: '{1} has {2}'
    found: '{1} has been found'
    informed: '{1} has been told something'
    announced: something has been said aloud in {1}
    asked: '{1} has been asked something'
    told: '{1} has been told {2}'
    story_told: '{1} has been told'
    cleaned: '{1} is clean'
    item_at: '{1} is at {2}'
    in_room: '{1} is in {2}'
    openable: '{1} can be opened'
    switchable: '{1} can be switched on and off'
