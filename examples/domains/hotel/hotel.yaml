# An example of a domain written only as a YAML file, with no PDDL: a delivery robot in a small hotel.
# Written for the CAS project (MIT licence) as a domain that no model or setting of the project was made
# for, with guest rooms named by number and places whose things the file says are found there.
# dev.jsonl (a development set) and reference.jsonl (held out) hold maintainer-written commands with the
# programs a person would write for them.
# yaml-language-server: $schema=../../../src/cas/domain/data/domain.schema.json
name: hotel
description: A delivery robot in a small hotel that brings items to guest rooms and helps the staff.
types:
  place: null
  room: place
  item: null
  person: null
entities:
  place:
    - {name: front_desk, aliases: [reception, front desk, lobby]}
    - {name: laundry, aliases: [laundry room]}
    - {name: restaurant, aliases: [dining room, breakfast room]}
    - {name: charging_dock, aliases: [dock, charger]}
  room:
    - {name: room_101, aliases: [room 101, one oh one]}
    - {name: room_102, aliases: [room 102]}
    - {name: room_205, aliases: [room 205, suite]}
  item:
    - {name: towels, aliases: [towel, fresh towels, bath towels], location: laundry}
    - {name: pillow, aliases: [extra pillow, pillows], location: laundry}
    - {name: room_key, aliases: [key card, room key, key], location: front_desk}
    - {name: breakfast_tray, aliases: [breakfast, tray, room service], location: restaurant}
    - {name: newspaper, aliases: [paper, morning paper], location: front_desk}
    - {name: luggage, aliases: [bags, suitcase, suitcases]}
  person:
    - {name: guest, aliases: [guests, customer]}
    - {name: receptionist, aliases: [desk clerk], location: front_desk}
    - {name: housekeeper, aliases: [cleaner, housekeeping], location: laundry}
    - {name: manager}
actions:
  navigate:
    description: drive to a place or a guest room
    params: [{name: place, types: [place]}]
    keywords: [go, drive, head, navigate, return]
    role: navigation
  load:
    description: load an item into the robot's tray
    params: [{name: item, types: [item]}]
    keywords: [pick up, take, get, grab, collect, load, fetch]
  unload:
    description: hand the item in the tray to a person
    params: [{name: item, types: [item]}, {name: recipient, types: [person]}]
    keywords: [give, hand, deliver, drop off]
  knock:
    description: knock on the door of a guest room
    params: [{name: room, types: [room]}]
    keywords: [knock, ring]
  announce:
    description: say something out loud
    params: [{name: message, types: [text]}]
    keywords: [say, tell, announce, inform, let know, ask]
  charge:
    description: recharge the battery at the dock
    params: []
    keywords: [charge, recharge]
examples:
  - command: Bring fresh towels to room 102.
    actions: 'navigate(laundry) load(towels) navigate(room_102) knock(room_102) unload(towels, guest)'
  - command: Tell the receptionist that room 101 is ready.
    actions: 'navigate(front_desk) announce("room 101 is ready")'
  - command: Go charge your battery.
    actions: 'navigate(charging_dock) charge()'
  - command: Take the guest's luggage to room 205.
    actions: 'load(luggage) navigate(room_205) unload(luggage, guest)'
