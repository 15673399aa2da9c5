"""A grocery store robot's domain written from docs/domain-format.md alone, as a new user would: no PDDL,
four worked examples, a verb ("bring") that two actions share, one of which guides a person and one
hands a thing."""

from pathlib import Path

STORE = """\
name: store
description: A shop-floor robot in a small grocery store that restocks shelves, helps customers and reports to staff.
types:
  aisle: null
  product: null
  person: null
  equipment: null
entities:
  aisle:
    - {name: produce, aliases: [produce section, fruit and vegetables]}
    - {name: dairy, aliases: [dairy aisle, dairy section]}
    - {name: bakery}
    - {name: checkout, aliases: [checkout counter, till, register]}
    - {name: stockroom, aliases: [storeroom, back room, stock room]}
    - {name: entrance, aliases: [front door, door]}
  product:
    - {name: milk}
    - {name: bananas, aliases: [banana]}
    - {name: bread, aliases: [loaf]}
    - {name: eggs, aliases: [egg]}
    - {name: cheese}
    - {name: apples, aliases: [apple]}
  equipment:
    - {name: cart, aliases: [trolley, shopping cart]}
    - {name: mop}
    - {name: price_gun, aliases: [price gun, label gun]}
    - {name: lights}
  person:
    - {name: customer, aliases: [shopper, client]}
    - {name: manager, aliases: [store manager, boss]}
    - {name: cashier}
actions:
  go_to:
    description: go to a part of the store
    params: [{name: aisle, types: [aisle]}]
    keywords: [go to, head to, move to]
    role: navigation
  pick:
    description: pick up a product or a piece of equipment
    params: [{name: item, types: [product, equipment]}]
    keywords: [pick up, take, get, grab, fetch]
  restock:
    description: put a product on the shelves of an aisle
    params: [{name: product, types: [product]}, {name: aisle, types: [aisle]}]
    keywords: [restock, stock, put, shelve, refill]
  guide:
    description: lead a person to a part of the store
    params: [{name: person, types: [person]}, {name: aisle, types: [aisle]}]
    keywords: [guide, show, lead, take, bring]
  hand:
    description: hand something to a person
    params: [{name: item, types: [product, equipment]}, {name: person, types: [person]}]
    keywords: [hand, give, bring]
  clean:
    description: clean an aisle
    params: [{name: aisle, types: [aisle]}]
    keywords: [clean, mop, wipe]
  switch_on:
    description: switch equipment on
    params: [{name: equipment, types: [equipment]}]
    keywords: [turn on, switch on]
  switch_off:
    description: switch equipment off
    params: [{name: equipment, types: [equipment]}]
    keywords: [turn off, switch off]
  tell:
    description: tell a person something
    params: [{name: person, types: [person]}, {name: message, types: [text]}]
    keywords: [tell, inform, let know, say, ask, remind]
examples:
  - command: Restock the milk in the dairy aisle.
    actions: 'go_to(stockroom) pick(milk) go_to(dairy) restock(milk, dairy)'
  - command: Show the customer where the bakery is.
    actions: 'guide(customer, bakery)'
  - command: Tell the manager that we are out of eggs.
    actions: 'tell(manager, "we are out of eggs")'
  - command: Clean the produce section.
    actions: 'go_to(produce) clean(produce)'
"""


def write_store(tmp_path: Path) -> Path:
    """The store domain written to `tmp_path`; the YAML file's path."""
    path = tmp_path / "store.yaml"
    path.write_text(STORE, encoding="utf-8")
    return path
