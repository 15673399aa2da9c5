"""A kitchen robot's domain written from docs/domain-format.md alone, as a new user would: no PDDL, three
worked examples that go to each station (so the way to places is read from them) and one that cooks a
thing before serving it (so the worked examples' fetch step reads `cook` where the way to places reads
`take`)."""

from pathlib import Path

CHEF = """\
name: chef
description: A kitchen robot that helps cook in a restaurant-style home kitchen with a pantry.
types:
  station: null
  food: null
  utensil: null
  appliance: null
  person: null
entities:
  station:
    - {name: counter, aliases: [kitchen counter, countertop, worktop]}
    - {name: stove, aliases: [stovetop, hob, cooker]}
    - {name: sink, aliases: [kitchen sink]}
    - {name: pantry, aliases: [larder, cupboard]}
    - {name: table, aliases: [dining table]}
    - {name: fridge, aliases: [refrigerator]}
  food:
    - {name: onions, aliases: [onion]}
    - {name: carrots, aliases: [carrot]}
    - {name: pasta, aliases: [spaghetti, noodles]}
    - {name: eggs, aliases: [egg]}
    - {name: soup}
    - {name: bread, aliases: [loaf, toast]}
    - {name: salad}
  utensil:
    - {name: knife, aliases: [chef's knife]}
    - {name: pot, aliases: [saucepan, pan]}
    - {name: plate, aliases: [plates, dish]}
    - {name: bowl, aliases: [bowls]}
    - {name: spoon, aliases: [ladle, wooden spoon]}
  appliance:
    - {name: oven}
    - {name: kettle}
    - {name: dishwasher}
    - {name: toaster}
  person:
    - {name: chef, aliases: [cook]}
    - {name: guest, aliases: [guests, diner]}
    - {name: user, aliases: [me]}
actions:
  go_to:
    description: go to a station of the kitchen
    params: [{name: station, types: [station]}]
    keywords: [go to, move to, head to]
    role: navigation
  take:
    description: take a food or a utensil
    params: [{name: item, types: [food, utensil]}]
    keywords: [take, get, grab, fetch, pick up]
  put:
    description: put a food or a utensil at a station
    params: [{name: item, types: [food, utensil]}, {name: station, types: [station]}]
    keywords: [put, place, set, leave, put away]
  chop:
    description: chop a food
    params: [{name: food, types: [food]}]
    keywords: [chop, cut, slice, dice]
  cook:
    description: cook a food on the stove
    params: [{name: food, types: [food]}]
    keywords: [cook, boil, fry, heat, warm up]
  stir:
    description: stir a food
    params: [{name: food, types: [food]}]
    keywords: [stir, mix]
  wash:
    description: wash a utensil
    params: [{name: utensil, types: [utensil]}]
    keywords: [wash, rinse, clean]
  turn_on:
    description: switch an appliance on
    params: [{name: appliance, types: [appliance]}]
    keywords: [turn on, switch on, start, preheat]
  turn_off:
    description: switch an appliance off
    params: [{name: appliance, types: [appliance]}]
    keywords: [turn off, switch off, stop]
  serve:
    description: serve a food to a person
    params: [{name: food, types: [food]}, {name: person, types: [person]}]
    keywords: [serve, bring, give, hand]
  say:
    description: say something
    params: [{name: text, types: [text]}]
    keywords: [say, tell, let know, announce, ask]
examples:
  - command: Chop the onions on the counter.
    actions: 'go_to(counter) chop(onions)'
  - command: Boil the pasta and serve it to the guests.
    actions: 'go_to(stove) cook(pasta) serve(pasta, guest)'
  - command: Get the eggs from the fridge and tell the chef they are ready.
    actions: 'go_to(fridge) take(eggs) say("the eggs are ready")'
"""


def write_chef(tmp_path: Path) -> Path:
    """The chef domain written to `tmp_path`; the YAML file's path."""
    path = tmp_path / "chef.yaml"
    path.write_text(CHEF, encoding="utf-8")
    return path
