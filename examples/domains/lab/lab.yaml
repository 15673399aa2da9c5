# An example of a domain written as a YAML file with its own PDDL (lab.pddl): a mobile assistant robot
# in a biology lab that fetches samples and supplies between rooms and runs the lab's machines. Written
# for the CAS project (MIT licence) as a domain with PDDL that no model or setting of the project was made
# for: its navigation action takes rooms only, and its PDDL says where everything is, so a step away from
# its thing's room needs the way there. dev.jsonl (a development set) and reference.jsonl (held out)
# hold maintainer-written commands with the programs a person would write for them.
# yaml-language-server: $schema=../../../src/cas/domain/data/domain.schema.json
name: lab
description: A mobile assistant robot in a biology lab that fetches samples and supplies and runs the machines.
types:
  room: null
  item: null
  machine: null
  person: null
entities:
  room:
    - {name: dock, aliases: [charging station, charger]}
    - {name: bench_room, aliases: [bench room, main lab, bench]}
    - {name: storage_room, aliases: [storage room, storage, stockroom, store room]}
    - {name: cold_room, aliases: [cold room, cold store]}
    - {name: office, aliases: [professor's office]}
  item:
    - {name: sample_rack, aliases: [samples, sample tubes, rack, sample rack, tubes]}
    - {name: gloves, aliases: [box of gloves, pair of gloves]}
    - {name: pipette_tips, aliases: [pipette tips, tips]}
    - {name: buffer, aliases: [buffer bottle, buffer solution]}
    - {name: notebook, aliases: [lab notebook]}
    - {name: plates, aliases: [petri dishes, culture plates]}
  machine:
    - {name: freezer}
    - {name: centrifuge}
    - {name: incubator}
  person: [technician, professor, student]
actions:
  go_to:
    description: drive to a room
    params: [{name: room, types: [room]}]
    keywords: [go, drive, move, head, return, come back]
    role: navigation
  pick:
    description: pick up an item in the room the robot is in
    params: [{name: item, types: [item]}]
    keywords: [pick, take, grab, get, fetch, collect]
  put_in:
    description: put the held item into a machine
    params: [{name: item, types: [item]}, {name: into, types: [machine]}]
    keywords: [put, place, load, store]
  hand_over:
    description: give the held item to a person in the room
    params: [{name: item, types: [item]}, {name: to, types: [person]}]
    keywords: [give, hand, deliver, bring]
  start:
    description: switch a machine on
    params: [{name: machine, types: [machine]}]
    keywords: [start, run, switch on, turn on]
  stop:
    description: switch a machine off
    params: [{name: machine, types: [machine]}]
    keywords: [stop, switch off, turn off]
  tell:
    description: say something to the people in the room
    params: [{name: message, types: [text]}]
    keywords: [tell, say, announce, remind, let know, inform]
examples:
  - command: Bring the gloves from the storage room to the technician.
    actions: 'go_to(storage_room) pick(gloves) go_to(bench_room) hand_over(gloves, technician)'
  - command: Put the buffer in the freezer.
    actions: 'go_to(bench_room) pick(buffer) go_to(cold_room) put_in(buffer, freezer)'
  - command: Start the centrifuge.
    actions: 'go_to(bench_room) start(centrifuge)'
  - command: Tell the professor the samples are ready.
    actions: 'go_to(office) tell("the samples are ready")'
pddl:
  domain: lab.pddl
  init:
    - robot_at dock
    - handempty
    - item_in sample_rack bench_room
    - item_in buffer bench_room
    - item_in plates bench_room
    - item_in notebook office
    - item_in gloves storage_room
    - item_in pipette_tips storage_room
    - machine_in freezer cold_room
    - machine_in centrifuge bench_room
    - machine_in incubator bench_room
    - person_in technician bench_room
    - person_in student bench_room
    - person_in professor office
