# An example of a domain written only as a YAML file, with no PDDL: a service robot in a small restaurant.
# Written for the CAS project (MIT licence) as a domain that no model or setting of the project was made
# for. dev.jsonl holds maintainer-written commands with the programs a person would write for them; it is
# a development set (settings of the generic default are chosen on it), not evaluation data.
# yaml-language-server: $schema=../../../src/cas/domain/data/domain.schema.json
name: restaurant
description: A service robot in a small restaurant.
types:
  place: null
  table: place
  person: null
  dish: null
  drink: null
entities:
  place:
    - {name: kitchen}
    - {name: bar}
    - {name: entrance, aliases: [door, front door]}
  table:
    - {name: table_1, aliases: [table one, first table]}
    - {name: table_2, aliases: [table two, second table]}
    - {name: window_table, aliases: [window table, table by the window]}
  person:
    - {name: chef, aliases: [cook], location: kitchen}
    - {name: guest, aliases: [customer, guests, customers]}
    - {name: manager, aliases: [boss]}
  dish:
    - {name: soup, location: kitchen}
    - {name: salad, location: kitchen}
    - {name: pasta, location: kitchen}
  drink:
    - {name: water, aliases: [glass of water], location: bar}
    - {name: coffee, location: bar}
    - {name: wine, aliases: [glass of wine], location: bar}
actions:
  go_to:
    description: move to a place or a table
    params: [{name: place, types: [place]}]
    keywords: [go to, move to, head to, walk to, drive to]
  greet:
    description: greet a person
    params: [{name: person, types: [person]}]
    keywords: [greet, welcome, say hello]
  seat:
    description: lead a person to a table
    params: [{name: person, types: [person]}, {name: table, types: [table]}]
    keywords: [seat, lead, show to, take to]
  take_order:
    description: take the order at a table
    params: [{name: table, types: [table]}]
    keywords: [take the order, take order, ask what they want, order]
  pick_up:
    description: pick up a dish or a drink
    params: [{name: item, types: [dish, drink]}]
    keywords: [pick up, get, grab, fetch, collect]
  serve:
    description: put a dish or drink on a table
    params: [{name: item, types: [dish, drink]}, {name: table, types: [table]}]
    keywords: [serve, bring, deliver, put on, place on]
  clear:
    description: clear the dishes from a table
    params: [{name: table, types: [table]}]
    keywords: [clear, clean up, tidy]
  say:
    description: say something
    params: [{name: text, types: [text]}]
    keywords: [say, tell, announce, ask, inform]
examples:
  - command: Bring the soup to table one.
    actions: 'go_to(kitchen) pick_up(soup) go_to(table_1) serve(soup, table_1)'
  - command: Welcome the guests and seat them at the window table.
    actions: 'go_to(entrance) greet(guest) seat(guest, window_table)'
