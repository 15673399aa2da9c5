# An example of a domain written as a YAML file with its own PDDL (warehouse.pddl): a mobile picking
# robot in a small warehouse whose people write the key steps only, as in the home domain (the planner
# fills in the way to each zone for the evaluator). Written for the CAS project (MIT licence) on
# 24 December 2026, after the office example, as a domain with PDDL that no model or setting of the
# project was made for; evaluated once before any change was made with it in view (docs/results.md).
# dev.jsonl (a development set) and reference.jsonl (held out) hold maintainer-written commands with
# the programs a person would write for them.
# yaml-language-server: $schema=../../../src/cas/domain/data/domain.schema.json
name: warehouse
description: A mobile picking robot in a small warehouse that moves boxes between zones and helps the staff.
plan_style: key_steps
types:
  zone: null
  item: null
  person: null
entities:
  zone:
    - {name: loading_dock, aliases: [dock, loading bay, receiving]}
    - {name: aisle_1, aliases: [aisle 1, aisle one, first aisle]}
    - {name: aisle_2, aliases: [aisle 2, aisle two, second aisle]}
    - {name: packing_station, aliases: [packing station, packing area, packing]}
    - {name: shipping_area, aliases: [shipping area, shipping, outbound]}
    - {name: charging_bay, aliases: [charging bay, charger, charging station]}
    - {name: office, aliases: [warehouse office]}
  item:
    - {name: small_box, aliases: [small box, small boxes, small parcel]}
    - {name: large_box, aliases: [large box, big box, large boxes]}
    - {name: pallet, aliases: [pallets]}
    - {name: tape, aliases: [packing tape, roll of tape]}
    - {name: labels, aliases: [shipping labels, label]}
    - {name: order_sheet, aliases: [order sheet, pick list, order]}
  person:
    - {name: supervisor, aliases: [boss, manager]}
    - {name: packer, aliases: [packers]}
    - {name: driver, aliases: [truck driver]}
actions:
  move_to:
    description: drive to a zone of the warehouse
    params: [{name: zone, types: [zone]}]
    keywords: [go, drive, move, head, navigate]
    role: navigation
  pick:
    description: pick up an item
    params: [{name: item, types: [item]}]
    keywords: [pick up, pick, take, get, grab, fetch, collect]
  place:
    description: put the item the robot carries down in a zone
    params: [{name: item, types: [item]}, {name: zone, types: [zone]}]
    keywords: [put, place, leave, drop off, store, move]
  hand:
    description: hand the item the robot carries to a person
    params: [{name: item, types: [item]}, {name: person, types: [person]}]
    keywords: [give, hand, deliver, bring]
  scan:
    description: scan the barcode of an item
    params: [{name: item, types: [item]}]
    keywords: [scan, check in, register]
  report:
    description: say something out loud
    params: [{name: message, types: [text]}]
    keywords: [tell, say, report, announce, inform, let know]
  charge:
    description: recharge the battery at the charging bay
    params: []
    keywords: [charge, recharge]
examples:
  - command: Take the small box to the packing station.
    actions: 'pick(small_box) place(small_box, packing_station)'
  - command: Bring the tape to the packer.
    actions: 'pick(tape) hand(tape, packer)'
  - command: Scan the large box.
    actions: 'scan(large_box)'
  - command: Tell the supervisor that the truck has arrived.
    actions: 'report("the truck has arrived")'
  - command: Go recharge.
    actions: 'move_to(charging_bay) charge()'
pddl:
  domain: warehouse.pddl
  init:
    - robot_at charging_bay
    - handempty
    - stored small_box aisle_1
    - stored large_box aisle_2
    - stored pallet loading_dock
    - stored tape packing_station
    - stored labels office
    - stored order_sheet office
    - works_in supervisor office
    - works_in packer packing_station
    - works_in driver loading_dock
    - charger charging_bay
