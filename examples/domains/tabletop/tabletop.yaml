# An example of a domain written only as files: a one-armed tabletop manipulator that stacks five coloured
# blocks. Its actions are the four of the Blocksworld domain of the International Planning Competition
# (IPC-2000: pick-up, put-down, stack, unstack; see docs/examples.md for the source). Written for the CAS
# project (MIT licence). The scene is fixed (pddl.init below): the red block stands on the blue one, the
# white block on the yellow one, the green block alone; every command of examples.jsonl and reference.jsonl
# starts from it.
# yaml-language-server: $schema=../../../src/cas/domain/data/domain.schema.json
name: tabletop
description: A one-armed tabletop manipulator stacking five coloured blocks (red on blue, white on yellow, green alone).

types:
  block: null

entities:
  block:
    - {name: red_block, aliases: [red, red one, red cube]}
    - {name: blue_block, aliases: [blue, blue one, blue cube]}
    - {name: green_block, aliases: [green, green one, green cube]}
    - {name: yellow_block, aliases: [yellow, yellow one, yellow cube]}
    - {name: white_block, aliases: [white, white one, white cube]}

kinds: [taking, placing]    # the editor's palette categories, in this order
plan_style: every_step      # people write every move here: the prompt asks for it, and steps that cannot run are repaired (+runnable=auto)
actions:
  pick_up:
    description: pick up a block that stands on the table, with nothing on it
    kind: taking
    params: [{name: block, types: [block]}]
    keywords: [pick up, pick, grab, take, get, lift, hold, grasp]
  put_down:
    description: put the held block down on the table
    kind: placing
    params: [{name: block, types: [block]}]
    keywords: [put down, set down, place, drop, release, lower, put]
  stack:
    description: put the held block on top of another block that has nothing on it
    kind: placing
    params: [{name: block, types: [block]}, {name: onto, types: [block]}]
    keywords: [stack, put on, place on, set on, pile, put onto]
  unstack:
    description: take a block, with nothing on it, off the block it stands on
    kind: taking
    params: [{name: block, types: [block]}, {name: from, types: [block]}]
    keywords: [unstack, take off, remove, lift off, pick off]

# Worked examples for few-shot prompts (kept out of reference.jsonl; a test checks).
examples:
  - command: Put the red block on the table.
    actions: 'unstack(red_block, blue_block) put_down(red_block)'
  - command: Stack the green block on the red block.
    actions: 'pick_up(green_block) stack(green_block, red_block)'
  - command: Put the white block on the green one.
    actions: 'unstack(white_block, yellow_block) stack(white_block, green_block)'
  - command: Put the blue block on the green block.
    actions: 'unstack(red_block, blue_block) put_down(red_block) pick_up(blue_block) stack(blue_block, green_block)'

pddl:
  domain: tabletop.pddl
  init:
    - handempty
    - ontable blue_block
    - on red_block blue_block
    - clear red_block
    - ontable yellow_block
    - on white_block yellow_block
    - clear white_block
    - ontable green_block
    - clear green_block
