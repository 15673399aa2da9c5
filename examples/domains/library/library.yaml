# An example of a domain written only as a YAML file, with no PDDL: a robot helper in a public library.
# Written for the CAS project (MIT licence) on 24 December 2026 as a domain that no model or setting of the
# project was made for: its held-out set (reference.jsonl) was written before the domain was first run, and
# evaluated at the code before and after that day's changes (docs/results.md). Books and things to fetch
# from where they are kept, shelving, people to guide or look for, devices, and two kinds of speech: to one
# person and out loud to the room.
# dev.jsonl (a development set) and reference.jsonl (held out) hold maintainer-written commands with the
# programs a person would write for them.
# yaml-language-server: $schema=../../../src/cas/domain/data/domain.schema.json
name: library
description: A robot helper in a public library that fetches and shelves books, guides readers and passes on messages.
types:
  area: null
  shelf: area
  book: null
  item: null
  device: null
  person: null
entities:
  area:
    - {name: front_desk, aliases: [circulation desk, checkout desk, desk, entrance]}
    - {name: reading_room, aliases: [reading area, reading hall]}
    - {name: children_section, aliases: [children's section, children's area, kids' corner, kids section]}
    - {name: study_room, aliases: [group study room, study area]}
    - {name: archive, aliases: [archives, basement]}
    - {name: charging_dock, aliases: [dock, charger, charging station]}
  shelf:
    - {name: fiction_shelf, aliases: [fiction shelves, fiction section, fiction]}
    - {name: history_shelf, aliases: [history shelves, history section, history]}
    - {name: science_shelf, aliases: [science shelves, science section, science]}
  book:
    - {name: atlas, aliases: [world atlas, map book], location: history_shelf}
    - {name: novel, aliases: [returned novel, the novel], location: front_desk}
    - {name: cookbook, aliases: [cook book, recipe book], location: front_desk}
    - {name: picture_book, aliases: [picture book, storybook, story book], location: children_section}
    - {name: dictionary, location: reading_room}
    - {name: textbook, aliases: [chemistry textbook, chemistry book, text book], location: science_shelf}
  item:
    - {name: laptop, aliases: [loan laptop, computer], location: front_desk}
    - {name: headphones, aliases: [headset, earphones], location: front_desk}
    - {name: library_card, aliases: [library card, card], location: front_desk}
    - {name: newspaper, aliases: [paper, today's paper], location: reading_room}
  device:
    - {name: lights, aliases: [light, lamps]}
    - {name: printer, aliases: [copier], location: study_room}
    - {name: projector, aliases: [beamer], location: study_room}
  person:
    - {name: librarian, location: front_desk}
    - {name: patron, aliases: [visitor, reader, customer, gentleman, lady], location: front_desk}
    - {name: child, aliases: [kid, little girl, little boy, boy, girl]}
    - {name: student, location: reading_room}
    - {name: volunteer}
actions:
  walk_to:
    description: drive to an area or a shelf
    params: [{name: place, types: [area]}]
    keywords: [go, walk, head, move, drive]
    role: navigation
  look_for:
    description: look around for a person whose whereabouts are unknown
    params: [{name: person, types: [person]}]
    keywords: [find, look for, search for, locate]
    role: search
  guide:
    description: lead a person to an area or a shelf
    params: [{name: person, types: [person]}, {name: place, types: [area]}]
    keywords: [guide, show, lead, escort, accompany]
  fetch:
    description: take a book or an item and carry it
    params: [{name: thing, types: [book, item]}]
    keywords: [get, fetch, grab, pick up, take, collect]
  hand:
    description: give the book or item the robot carries to a person
    params: [{name: thing, types: [book, item]}, {name: person, types: [person]}]
    keywords: [give, hand, bring, deliver, lend]
  shelve:
    description: put the book the robot carries on a shelf
    params: [{name: book, types: [book]}, {name: shelf, types: [shelf]}]
    keywords: [shelve, reshelve, put back, put away]
  leave:
    description: leave the book or item the robot carries in an area
    params: [{name: thing, types: [book, item]}, {name: place, types: [area]}]
    keywords: [leave, drop off, put, place, set down]
  turn_on:
    description: switch a device on
    params: [{name: device, types: [device]}]
    keywords: [turn on, switch on, start]
  turn_off:
    description: switch a device off
    params: [{name: device, types: [device]}]
    keywords: [turn off, switch off, shut down]
  inform:
    description: say something quietly to one person
    params: [{name: person, types: [person]}, {name: message, types: [text]}]
    keywords: [tell, inform, let know, remind, ask]
  announce:
    description: say something out loud to everyone in the room
    params: [{name: message, types: [text]}]
    keywords: [announce, call out, say out loud]
  charge:
    description: recharge the battery at the charging dock
    params: []
    keywords: [charge, recharge]
examples:
  - command: Bring the atlas to the patron.
    actions: 'walk_to(history_shelf) fetch(atlas) walk_to(front_desk) hand(atlas, patron)'
  - command: Shelve the cookbook in the science section.
    actions: 'walk_to(front_desk) fetch(cookbook) walk_to(science_shelf) shelve(cookbook, science_shelf)'
  - command: Tell the librarian that the printer is out of paper.
    actions: 'walk_to(front_desk) inform(librarian, "the printer is out of paper")'
  - command: Show the student to the study room.
    actions: 'walk_to(reading_room) guide(student, study_room)'
  - command: Turn off the lights in the reading room.
    actions: 'walk_to(reading_room) turn_off(lights)'
  - command: Go recharge.
    actions: 'walk_to(charging_dock) charge()'
