# An example of a domain written only as a YAML file, with no PDDL: a delivery robot on a hospital ward.
# Written for the CAS project (MIT licence) as a second domain that no model or setting of the project was
# made for. dev.jsonl holds maintainer-written commands with the programs a person would write for them; it
# is a development set (settings of the generic default are chosen on it), not evaluation data.
# yaml-language-server: $schema=../../../src/cas/domain/data/domain.schema.json
name: ward
description: A delivery robot on a hospital ward.
types:
  place: null
  room: place
  person: null
  item: null
entities:
  place:
    - {name: nurses_station, aliases: [nurses station, nurse station, front desk]}
    - {name: pharmacy}
    - {name: supply_room, aliases: [supply room, storeroom]}
    - {name: lab, aliases: [laboratory]}
  room:
    - {name: room_101, aliases: [room 101, room one oh one]}
    - {name: room_102, aliases: [room 102]}
  person:
    - {name: nurse}
    - {name: doctor}
    - {name: patient}
  item:
    - {name: medicine, aliases: [medication, pills]}
    - {name: blanket}
    - {name: sample, aliases: [blood sample]}
    - {name: water, aliases: [water jug, glass of water]}
    - {name: chart, aliases: [patient chart]}
actions:
  navigate:
    description: drive to a place or room
    params: [{name: place, types: [place]}]
    keywords: [go to, drive to, navigate to, head to]
  pick:
    description: take an item
    params: [{name: item, types: [item]}]
    keywords: [pick up, take, get, grab, fetch, collect]
  drop_off:
    description: leave an item in a place
    params: [{name: item, types: [item]}, {name: place, types: [place]}]
    keywords: [drop off, leave, deliver, bring, take to]
  hand_over:
    description: give an item to a person
    params: [{name: item, types: [item]}, {name: person, types: [person]}]
    keywords: [give, hand, hand over]
  find:
    description: look for a person
    params: [{name: person, types: [person]}]
    keywords: [find, look for, locate, search for]
  speak:
    description: say something
    params: [{name: text, types: [text]}]
    keywords: [say, tell, announce, remind, let know, ask]
  wait:
    description: wait for a while
    params: []
    keywords: [wait, stay]
examples:
  - command: Take the medicine from the pharmacy to room 101.
    actions: 'navigate(pharmacy) pick(medicine) navigate(room_101) drop_off(medicine, room_101)'
  - command: Find the nurse and tell her the lab results are ready.
    actions: 'find(nurse) speak("the lab results are ready")'
