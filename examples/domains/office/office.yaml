# An example of a domain written only as a YAML file, with no PDDL: an assistant robot in a small office.
# Written for the CAS project (MIT licence) on 24 December 2026 as a domain that no model or setting of the
# project was made for. It was evaluated once, before any change was made with it in view (docs/results.md):
# a hand-over to a person and a drop-off at a place, a person to look for, a visitor to escort, devices
# to switch, and speech with whom it is said to.
# dev.jsonl (a development set) and reference.jsonl (held out) hold maintainer-written commands with the
# programs a person would write for them.
# yaml-language-server: $schema=../../../src/cas/domain/data/domain.schema.json
name: office
description: An assistant robot in a small office that carries things, guides visitors and passes on messages.
types:
  place: null
  room: place
  item: null
  device: null
  person: null
entities:
  place:
    - {name: reception, aliases: [front desk, lobby, entrance]}
    - {name: kitchen, aliases: [break room, pantry, kitchenette]}
    - {name: mail_room, aliases: [mailroom, post room]}
    - {name: copy_room, aliases: [printer room, print room]}
    - {name: supply_closet, aliases: [supply room, storeroom, supplies]}
    - {name: charging_station, aliases: [charger, dock]}
  room:
    - {name: meeting_room, aliases: [conference room, boardroom]}
    - {name: office_a, aliases: [anna's office, office a]}
    - {name: office_b, aliases: [ben's office, office b]}
  item:
    - {name: coffee, aliases: [cup of coffee, a coffee], location: kitchen}
    - {name: water, aliases: [bottle of water, glass of water], location: kitchen}
    - {name: snacks, aliases: [cookies, biscuits], location: kitchen}
    - {name: package, aliases: [parcel, delivery, box], location: mail_room}
    - {name: mail, aliases: [letters, post], location: mail_room}
    - {name: printout, aliases: [print job, prints, printed pages, report], location: copy_room}
    - {name: paper, aliases: [printer paper, ream of paper], location: supply_closet}
    - {name: markers, aliases: [whiteboard markers, pens], location: supply_closet}
    - {name: badge, aliases: [visitor badge, id badge], location: reception}
    - {name: laptop, aliases: [computer, notebook]}
  device:
    - {name: lights, aliases: [light, lamp]}
    - {name: projector, aliases: [beamer], location: meeting_room}
    - {name: coffee_machine, aliases: [coffee maker], location: kitchen}
    - {name: printer, aliases: [copier], location: copy_room}
  person:
    - {name: anna, location: office_a}
    - {name: ben, location: office_b}
    - {name: visitor, aliases: [guest, client, visitors], location: reception}
    - {name: intern}
    - {name: receptionist, location: reception}
    - {name: team, aliases: [everyone, colleagues, staff]}
actions:
  go_to:
    description: drive to a place or a room
    params: [{name: place, types: [place]}]
    keywords: [go, drive, head, move, navigate]
    role: navigation
    kind: moving
  find:
    description: look around for a person whose whereabouts are unknown
    params: [{name: person, types: [person]}]
    keywords: [find, look for, search for, locate]
    role: search
    kind: moving
  escort:
    description: guide a person to a place
    params: [{name: person, types: [person]}, {name: place, types: [place]}]
    keywords: [escort, guide, show, lead, accompany]
    kind: moving
  pick_up:
    description: pick up an item and carry it
    params: [{name: item, types: [item]}]
    keywords: [pick up, take, get, grab, fetch, collect]
    kind: carrying
  give:
    description: hand the item the robot carries to a person
    params: [{name: item, types: [item]}, {name: person, types: [person]}]
    keywords: [give, hand, deliver, bring]
    kind: carrying
  drop_off:
    description: leave the item the robot carries at a place
    params: [{name: item, types: [item]}, {name: place, types: [place]}]
    keywords: [drop off, leave, put, place]
    kind: carrying
  switch_on:
    description: switch a device on
    params: [{name: device, types: [device]}]
    keywords: [switch on, turn on, start]
    kind: devices
  switch_off:
    description: switch a device off
    params: [{name: device, types: [device]}]
    keywords: [switch off, turn off, shut down]
    kind: devices
  tell:
    description: say something to a person
    params: [{name: person, types: [person]}, {name: message, types: [text]}]
    keywords: [tell, say, let know, remind, inform, ask, announce]
    kind: talking
  charge:
    description: recharge the battery at the charging station
    params: []
    keywords: [charge, recharge]
    kind: moving
kinds: [moving, carrying, devices, talking]
examples:
  - command: Bring a coffee to Anna.
    actions: 'go_to(kitchen) pick_up(coffee) go_to(office_a) give(coffee, anna)'
  - command: Tell Ben that the meeting has been moved to three.
    actions: 'go_to(office_b) tell(ben, "the meeting has been moved to three")'
  - command: Show the visitor to the meeting room.
    actions: 'go_to(reception) escort(visitor, meeting_room)'
  - command: Take the package to the reception.
    actions: 'go_to(mail_room) pick_up(package) go_to(reception) drop_off(package, reception)'
  - command: Go charge your battery.
    actions: 'go_to(charging_station) charge()'
