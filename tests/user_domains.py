"""Domains written from docs/domain-format.md alone, as a new user would (no PDDL, three or four worked
examples each), for the tests that need a domain nobody tuned the pipeline for.

- `CHEF`: a kitchen robot whose worked examples go to each station (so the way to places is read from
  them) and cook a thing before serving it (so the examples' fetch step reads `cook` where the way to
  places reads `take`).
- `STORE`: a grocery store robot with a verb ("bring") that two actions share, one of which guides a
  person and one hands a thing.
- `SCHOOL`: a school's helper robot whose devices are things like any other (the fetch step could take
  the projector) and whose things have a home to be put back to ("take the books back to the library").
- `GARDEN`: a robot gardener whose tools are kept in the shed ("put the rake away" sends it there) and
  whose switching actions also open and close the greenhouse vent.
- `BAR`: a robot arm behind a cocktail bar, with no way to places at all, whose fetch step (`pick`)
  comes before each pour, and whose speech action greets and thanks with no worked example of either.
- `MUSEUM`: a guide robot in an art museum that leads visitors to exhibits, explains them, runs the
  displays and hands out maps; its speech action thanks and welcomes, with no worked example of either.
- `VET`: an assistant robot in a veterinary clinic whose worked examples never go anywhere, but look for
  a person before handing them a thing or speaking to them (`find(owner) say(...)`), and take a thing
  with another step between the taking and the handing.
- `FARM`: a farm robot whose speech action takes whom it is said to (`tell(person, message)`), whose
  feeding takes the food ("feed the sheep some hay") and whose chicken feed is named `feed`, the
  feeding's own verb.
"""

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

SCHOOL = """\
name: school
description: A helper robot in a primary school that carries things between rooms and helps teachers.
types:
  place: null
  room: place
  thing: null
  person: null
entities:
  room:
    - {name: classroom, aliases: [class room, classroom 3, class]}
    - {name: library, aliases: [school library]}
    - {name: gym, aliases: [gymnasium, sports hall]}
    - {name: cafeteria, aliases: [canteen, lunch room]}
    - {name: office, aliases: [main office, school office]}
  place:
    - {name: whiteboard, aliases: [board]}
    - {name: teacher_desk, aliases: [teacher's desk, desk]}
    - {name: storage_closet, aliases: [closet, supply closet]}
  thing:
    - {name: books, aliases: [book, reading books], location: library}
    - {name: balls, aliases: [ball, basketballs, footballs], location: gym}
    - {name: lunch_trays, aliases: [lunch tray, trays, lunch], location: cafeteria}
    - {name: markers, aliases: [marker, pens], location: storage_closet}
    - {name: worksheets, aliases: [worksheet, handouts, copies], location: office}
    - {name: projector}
    - {name: lights, aliases: [light, classroom lights]}
  person:
    - {name: teacher, aliases: [ms smith, miss smith]}
    - {name: principal, aliases: [headteacher, head teacher], location: office}
    - {name: students, aliases: [student, kids, children, pupils]}
    - {name: janitor, aliases: [caretaker]}
actions:
  go_to:
    description: go to a room or a place in a room
    params: [{name: place, types: [place]}]
    keywords: [go, walk, head, return]
    role: navigation
  pick_up:
    description: pick up a thing
    params: [{name: thing, types: [thing]}]
    keywords: [pick up, take, get, grab, fetch, collect]
  hand_over:
    description: give the thing the robot holds to a person
    params: [{name: thing, types: [thing]}, {name: person, types: [person]}]
    keywords: [give, hand, deliver, bring]
  put_down:
    description: put the thing the robot holds at a place
    params: [{name: thing, types: [thing]}, {name: place, types: [place]}]
    keywords: [put, place, leave, drop off, return]
  switch_on:
    description: turn a device on
    params: [{name: device, types: [thing]}]
    keywords: [turn on, switch on]
  switch_off:
    description: turn a device off
    params: [{name: device, types: [thing]}]
    keywords: [turn off, switch off]
  wipe:
    description: clean a surface
    params: [{name: surface, types: [place]}]
    keywords: [clean, wipe, erase]
  speak:
    description: say something out loud
    params: [{name: words, types: [text]}]
    keywords: [say, tell, announce, remind, let know, ask]
examples:
  - command: Bring the worksheets to the teacher.
    actions: 'go_to(office) pick_up(worksheets) go_to(classroom) hand_over(worksheets, teacher)'
  - command: Tell the students that lunch is ready.
    actions: 'go_to(classroom) speak("Lunch is ready.")'
  - command: Clean the whiteboard.
    actions: 'go_to(whiteboard) wipe(whiteboard)'
  - command: Put the balls back in the storage closet.
    actions: 'go_to(gym) pick_up(balls) go_to(storage_closet) put_down(balls, storage_closet)'
"""

GARDEN = """\
name: garden
description: A robot gardener that looks after a greenhouse, a vegetable patch and the tools in the shed.
types:
  place: null
  bed: place
  plant: null
  tool: null
  device: null
  person: null
entities:
  place:
    - {name: greenhouse, aliases: [glasshouse, hothouse]}
    - {name: shed, aliases: [tool shed, garden shed]}
    - {name: patio, aliases: [terrace, deck]}
    - {name: compost_bin, aliases: [compost, compost heap, compost pile]}
    - {name: house, aliases: [kitchen, back door, inside]}
  bed:
    - {name: vegetable_patch, aliases: [vegetable garden, veggie patch, vegetable bed]}
    - {name: flower_bed, aliases: [flowerbed, flowers bed, borders]}
    - {name: lawn, aliases: [grass, yard]}
  plant:
    - {name: tomatoes, aliases: [tomato, tomato plants], location: greenhouse}
    - {name: roses, aliases: [rose, rose bush, rosebush], location: flower_bed}
    - {name: lettuce, aliases: [salad, lettuces], location: vegetable_patch}
    - {name: strawberries, aliases: [strawberry], location: vegetable_patch}
    - {name: orchid, aliases: [orchids], location: greenhouse}
  tool:
    - {name: watering_can, aliases: [watering can, can], location: shed}
    - {name: shears, aliases: [pruning shears, secateurs, clippers], location: shed}
    - {name: basket, aliases: [harvest basket, trug], location: shed}
    - {name: rake, location: shed}
    - {name: hose, aliases: [garden hose], location: patio}
    - {name: fertilizer, aliases: [plant food, feed], location: shed}
  device:
    - {name: sprinkler, aliases: [sprinklers, irrigation]}
    - {name: mower, aliases: [lawnmower, lawn mower], location: shed}
    - {name: grow_lights, aliases: [grow light, greenhouse lights, lamps], location: greenhouse}
    - {name: vent, aliases: [window, greenhouse window, vents], location: greenhouse}
  person:
    - {name: owner, aliases: [me, homeowner, boss]}
    - {name: neighbour, aliases: [neighbor, mrs jones]}
    - {name: gardener, aliases: [tom, the gardener]}
actions:
  go_to:
    description: move to a place in the garden
    params: [{name: place, types: [place]}]
    keywords: [go, walk, head, move, drive]
    role: navigation
  take:
    description: pick up a tool and carry it
    params: [{name: tool, types: [tool]}]
    keywords: [take, get, fetch, grab, pick up, collect]
  put:
    description: put the tool the robot carries at a place
    params: [{name: tool, types: [tool]}, {name: place, types: [place]}]
    keywords: [put, put away, leave, put back, return, store]
  give:
    description: hand the tool or harvest the robot carries to a person
    params: [{name: tool, types: [tool]}, {name: person, types: [person]}]
    keywords: [give, hand, bring, pass]
  water:
    description: water a plant or a bed
    params: [{name: plant, types: [plant, bed]}]
    keywords: [water, sprinkle, irrigate]
  prune:
    description: cut back a plant with the shears
    params: [{name: plant, types: [plant]}]
    keywords: [prune, trim, cut back, deadhead]
  harvest:
    description: pick the ripe produce of a plant into the basket
    params: [{name: plant, types: [plant]}]
    keywords: [harvest, pick, gather]
  feed:
    description: give fertilizer to a plant or a bed
    params: [{name: plant, types: [plant, bed]}]
    keywords: [fertilize, fertilise, feed]
  mow:
    description: mow the lawn with the mower
    params: [{name: lawn, types: [bed]}]
    keywords: [mow, cut the grass]
  rake_up:
    description: rake leaves off a bed or the lawn
    params: [{name: bed, types: [bed]}]
    keywords: [rake, clear the leaves]
  switch_on:
    description: turn a device on or open it
    params: [{name: device, types: [device]}]
    keywords: [turn on, switch on, start, open]
  switch_off:
    description: turn a device off or close it
    params: [{name: device, types: [device]}]
    keywords: [turn off, switch off, stop, close, shut]
  tell:
    description: say something to a person
    params: [{name: person, types: [person]}, {name: message, types: [text]}]
    keywords: [tell, let know, remind, ask, warn]
examples:
  - command: Water the tomatoes.
    actions: 'go_to(shed) take(watering_can) go_to(greenhouse) water(tomatoes)'
  - command: Bring me the shears.
    actions: 'go_to(shed) take(shears) go_to(house) give(shears, owner)'
  - command: Tell the neighbour the hedge will be trimmed tomorrow.
    actions: 'tell(neighbour, "the hedge will be trimmed tomorrow")'
  - command: Mow the lawn.
    actions: 'go_to(lawn) mow(lawn)'
  - command: Open the greenhouse window.
    actions: 'go_to(greenhouse) switch_on(vent)'
  - command: Put the rake back in the shed.
    actions: 'go_to(shed) put(rake, shed)'
"""

BAR = """\
name: bar
description: A robot arm behind a cocktail bar that mixes drinks and serves them to customers at the counter.
types:
  spot: null
  container: spot
  bottle: null
  ingredient: null
  glass: null
  person: null
entities:
  spot:
    - {name: counter, aliases: [bar counter, bar]}
    - {name: sink, aliases: [washing up]}
    - {name: shelf, aliases: [back shelf]}
  container:
    - {name: shaker, aliases: [cocktail shaker]}
    - {name: ice_bucket, aliases: [ice bucket]}
  bottle:
    - {name: gin, aliases: [gin bottle]}
    - {name: rum, aliases: [rum bottle]}
    - {name: tonic, aliases: [tonic water]}
    - {name: cola, aliases: [coke]}
    - {name: orange_juice, aliases: [orange juice, oj]}
  ingredient:
    - {name: ice, aliases: [ice cubes]}
    - {name: lime, aliases: [lime wedge, limes]}
    - {name: mint, aliases: [mint leaves]}
  glass:
    - {name: highball_glass, aliases: [highball, tall glass, glass]}
    - {name: martini_glass, aliases: [martini glass, cocktail glass]}
    - {name: pint_glass, aliases: [pint glass, pint]}
  person:
    - {name: customer, aliases: [guest, client, gentleman, lady]}
    - {name: bartender, aliases: [barman, barmaid, sam]}
actions:
  pick:
    description: pick up a bottle, a glass or an ingredient
    params: [{name: thing, types: [bottle, glass, ingredient]}]
    keywords: [pick up, take, grab, get]
  place:
    description: set the held thing down at a spot
    params: [{name: thing, types: [bottle, glass, ingredient]}, {name: spot, types: [spot]}]
    keywords: [put, place, set down, put back, return]
  pour:
    description: pour from the held bottle into a glass or the shaker
    params: [{name: bottle, types: [bottle]}, {name: into, types: [glass, container]}]
    keywords: [pour, fill, top up]
  add:
    description: drop an ingredient into a glass or the shaker
    params: [{name: ingredient, types: [ingredient]}, {name: into, types: [glass, container]}]
    keywords: [add, drop in, garnish]
  shake:
    description: shake the shaker
    params: []
    keywords: [shake, mix]
  serve:
    description: slide a glass across the counter to a person
    params: [{name: glass, types: [glass]}, {name: person, types: [person]}]
    keywords: [serve, give, hand, bring]
  wash:
    description: wash a glass or the shaker in the sink
    params: [{name: thing, types: [glass, container]}]
    keywords: [wash, rinse, clean]
  say:
    description: say something to the customer
    params: [{name: text, types: [text]}]
    keywords: [say, tell, ask, greet, thank]
examples:
  - command: Make a gin and tonic for the customer.
    actions: >-
      pick(highball_glass) add(ice, highball_glass) pick(gin) pour(gin, highball_glass) pick(tonic)
      pour(tonic, highball_glass) serve(highball_glass, customer)
  - command: Wash the martini glass.
    actions: 'wash(martini_glass)'
  - command: Ask the guest what they would like to drink.
    actions: 'say("What would you like to drink?")'
  - command: Put the rum back on the shelf.
    actions: 'place(rum, shelf)'
"""


MUSEUM = """\
name: museum
description: A guide robot in a small art museum that leads visitors, hands out things, tidies up and runs the displays.
types:
  place: null
  room: place
  exhibit: null
  device: null
  item: null
  person: null
entities:
  room:
    - {name: lobby, aliases: [entrance hall, front hall, entrance]}
    - {name: gallery_1, aliases: [gallery one, first gallery, modern art room]}
    - {name: gallery_2, aliases: [gallery two, second gallery, sculpture room]}
    - {name: cafe, aliases: [coffee shop, museum cafe]}
    - {name: gift_shop, aliases: [gift shop, shop, store]}
    - {name: storage_room, aliases: [storage room, storeroom, back room]}
  place:
    - {name: front_desk, aliases: [front desk, reception, ticket desk, info desk]}
    - {name: restroom, aliases: [restrooms, toilets, bathroom]}
  exhibit:
    - {name: mona_lisa_copy, aliases: [mona lisa, the painting, mona lisa copy]}
    - {name: dinosaur_skeleton, aliases: [dinosaur, skeleton, t rex]}
    - {name: bronze_statue, aliases: [statue, bronze statue, sculpture]}
  device:
    - {name: projector, aliases: [video projector]}
    - {name: gallery_lights, aliases: [lights, gallery lights, lamps]}
    - {name: audio_player, aliases: [audio player, speaker system, music]}
  item:
    - {name: brochure, aliases: [brochures, leaflet, map, museum map], location: front_desk}
    - {name: audio_guide, aliases: [audio guide, headphones, headset], location: front_desk}
    - {name: umbrella, aliases: [umbrellas]}
    - {name: lost_wallet, aliases: [wallet, lost wallet]}
    - {name: wheelchair, aliases: [wheel chair]}
  person:
    - {name: visitor, aliases: [guest, tourist, lady, gentleman, kid, child, family]}
    - {name: guard, aliases: [security guard, security]}
    - {name: curator, aliases: [director, manager, dr smith]}
actions:
  go_to:
    description: move to a place or a room
    params: [{name: destination, types: [place]}]
    keywords: [go, walk, move, head, drive, return]
    role: navigation
    kind: moving
  guide:
    description: lead a person to a place
    params: [{name: person, types: [person]}, {name: destination, types: [place, exhibit]}]
    keywords: [guide, lead, show the way, take, escort, accompany]
    kind: moving
  find:
    description: look for a person
    params: [{name: person, types: [person]}]
    keywords: [find, look for, locate, search for]
    role: search
    kind: moving
  pick_up:
    description: pick up an item
    params: [{name: item, types: [item]}]
    keywords: [pick up, grab, take, get, fetch, collect]
    kind: handling
  give:
    description: hand the held item to a person
    params: [{name: item, types: [item]}, {name: person, types: [person]}]
    keywords: [give, hand, bring, offer, deliver]
    kind: handling
  leave:
    description: put the held item down at a place
    params: [{name: item, types: [item]}, {name: place, types: [place]}]
    keywords: [put, leave, drop off, store, place, put away]
    kind: handling
  clean:
    description: clean a room or a place
    params: [{name: place, types: [place]}]
    keywords: [clean, mop, sweep, tidy, vacuum]
    kind: tidying
  switch_on:
    description: turn a device on
    params: [{name: device, types: [device]}]
    keywords: [turn on, switch on, start, play]
    kind: devices
  switch_off:
    description: turn a device off
    params: [{name: device, types: [device]}]
    keywords: [turn off, switch off, stop, shut off]
    kind: devices
  explain:
    description: tell about an exhibit
    params: [{name: exhibit, types: [exhibit]}]
    keywords: [explain, describe, present, talk about]
    kind: talking
  say:
    description: say something
    params: [{name: text, types: [text]}]
    keywords: [say, tell, announce, greet, welcome, thank, remind, warn]
    kind: talking
  ask:
    description: ask something
    params: [{name: text, types: [text]}]
    keywords: [ask]
    kind: talking
examples:
  - command: Take the visitor to the statue and tell them about it.
    actions: 'guide(visitor, bronze_statue) explain(bronze_statue)'
  - command: Bring a map to the guest in the lobby.
    actions: 'pick_up(brochure) go_to(lobby) give(brochure, visitor)'
  - command: Turn off the projector in the first gallery.
    actions: 'go_to(gallery_1) switch_off(projector)'
  - command: Tell the guard that the cafe is closing.
    actions: 'find(guard) say("The cafe is closing.")'
  - command: Clean the restrooms.
    actions: 'clean(restroom)'
"""


VET = """\
name: vet_clinic
description: An assistant robot in a small veterinary clinic that fetches supplies, moves animals' carriers, talks with owners and keeps rooms clean.
types:
  place: null
  room: place
  container: place
  supply: null
  animal: null
  person: null
entities:
  room:
    - {name: waiting_room, aliases: [waiting room, waiting area, lobby]}
    - {name: exam_room, aliases: [exam room, examination room, consultation room]}
    - {name: surgery, aliases: [operating room, surgery room]}
    - {name: kennels, aliases: [kennel, kennel room, boarding room]}
    - {name: pharmacy, aliases: [dispensary, medicine room]}
  container:
    - {name: supply_cabinet, aliases: [supply cabinet, cupboard, cabinet]}
    - {name: fridge, aliases: [refrigerator, vaccine fridge]}
  place:
    - {name: reception_desk, aliases: [reception, front desk, counter]}
    - {name: exam_table, aliases: [exam table, table]}
  supply:
    - {name: bandage, aliases: [bandages, gauze], location: supply_cabinet}
    - {name: syringe, aliases: [syringes, needle], location: supply_cabinet}
    - {name: vaccine, aliases: [vaccines, shot, rabies vaccine], location: fridge}
    - {name: treats, aliases: [treat, dog treats, snacks], location: reception_desk}
    - {name: leash, aliases: [lead, dog leash], location: reception_desk}
    - {name: carrier, aliases: [cat carrier, pet carrier, crate]}
    - {name: chart, aliases: [file, medical record, patient file], location: reception_desk}
    - {name: towel, aliases: [towels], location: supply_cabinet}
  animal:
    - {name: dog, aliases: [puppy, labrador, rex]}
    - {name: cat, aliases: [kitten, whiskers]}
  person:
    - {name: owner, aliases: [client, pet owner, customer, mrs jones]}
    - {name: vet, aliases: [doctor, veterinarian, dr lee]}
    - {name: nurse, aliases: [vet nurse, technician, assistant]}
actions:
  go_to:
    description: move to a place or a room
    params: [{name: destination, types: [place]}]
    keywords: [go, walk, move, head, return, come]
    role: navigation
    kind: moving
  find:
    description: look for a person or an animal
    params: [{name: who, types: [person, animal]}]
    keywords: [find, look for, locate, search for]
    role: search
    kind: moving
  open:
    description: open a container
    params: [{name: container, types: [container]}]
    keywords: [open, unlock]
    kind: handling
  close:
    description: close a container
    params: [{name: container, types: [container]}]
    keywords: [close, shut, lock]
    kind: handling
  take:
    description: take a supply
    params: [{name: supply, types: [supply]}]
    keywords: [take, get, grab, fetch, pick up, collect]
    kind: handling
  put:
    description: put the held supply at a place
    params: [{name: supply, types: [supply]}, {name: place, types: [place]}]
    keywords: [put, place, leave, store, put away, drop off]
    kind: handling
  hand:
    description: hand the held supply to a person
    params: [{name: supply, types: [supply]}, {name: person, types: [person]}]
    keywords: [give, hand, bring, pass, deliver]
    kind: handling
  lead:
    description: lead a person or an animal to a room
    params: [{name: who, types: [person, animal]}, {name: room, types: [room]}]
    keywords: [lead, walk, take, escort, show, bring]
    kind: moving
  feed:
    description: give an animal treats
    params: [{name: animal, types: [animal]}]
    keywords: [feed, treat]
    kind: caring
  weigh:
    description: weigh an animal
    params: [{name: animal, types: [animal]}]
    keywords: [weigh]
    kind: caring
  clean:
    description: clean a room or a place
    params: [{name: place, types: [place]}]
    keywords: [clean, disinfect, wipe, mop, tidy]
    kind: caring
  say:
    description: say something to the people here
    params: [{name: text, types: [text]}]
    keywords: [say, tell, announce, greet, welcome, thank, remind, let know]
    kind: talking
  ask:
    description: ask something
    params: [{name: text, types: [text]}]
    keywords: [ask]
    kind: talking
examples:
  - command: Bring a bandage to the vet.
    actions: 'take(bandage) find(vet) hand(bandage, vet)'
  - command: Take the dog to the exam room and weigh him.
    actions: 'lead(dog, exam_room) weigh(dog)'
  - command: Tell the owner the doctor will see them soon.
    actions: 'find(owner) say("The doctor will see you soon.")'
  - command: Get a vaccine from the fridge.
    actions: 'open(fridge) take(vaccine) close(fridge)'
  - command: Disinfect the exam table.
    actions: 'clean(exam_table)'
"""


FARM = """\
name: farm
description: A farm robot that tends animals and crops, carries produce and tools, minds the gates and passes messages between the people who work there.
types:
  place: null
  building: place
  field: place
  gate: null
  animal: null
  produce: null
  tool: null
  person: null
entities:
  building:
    - {name: barn, aliases: [the barn, cow shed]}
    - {name: coop, aliases: [chicken coop, hen house]}
    - {name: farmhouse, aliases: [house, kitchen, home]}
    - {name: shed, aliases: [tool shed, workshop]}
    - {name: greenhouse, aliases: [glasshouse, hothouse]}
  field:
    - {name: pasture, aliases: [meadow, paddock]}
    - {name: orchard, aliases: [apple trees]}
    - {name: vegetable_patch, aliases: [vegetable garden, veggie patch, garden]}
  gate:
    - {name: pasture_gate, aliases: [pasture gate, field gate, gate]}
    - {name: coop_door, aliases: [coop door, hen house door]}
    - {name: barn_door, aliases: [barn door, barn doors]}
  animal:
    - {name: chickens, aliases: [hens, chicken, the chickens]}
    - {name: cows, aliases: [cow, cattle, the herd, daisy]}
    - {name: sheep, aliases: [lambs, flock]}
    - {name: dog, aliases: [sheepdog, rover]}
  produce:
    - {name: eggs, aliases: [egg, the eggs]}
    - {name: milk, aliases: [milk churn]}
    - {name: apples, aliases: [apple]}
    - {name: tomatoes, aliases: [tomato]}
    - {name: hay, aliases: [hay bale, bale of hay, straw]}
    - {name: feed, aliases: [chicken feed, grain, corn]}
  tool:
    - {name: bucket, aliases: [pail, water bucket]}
    - {name: basket, aliases: [egg basket]}
    - {name: shovel, aliases: [spade]}
    - {name: hose, aliases: [garden hose]}
    - {name: wheelbarrow, aliases: [barrow, cart]}
  person:
    - {name: farmer, aliases: [boss, tom, the farmer]}
    - {name: helper, aliases: [farmhand, anna, apprentice]}
    - {name: visitor, aliases: [visitors, neighbour, neighbor, customer]}
actions:
  go:
    description: go to a building or a field
    params: [{name: place, types: [place]}]
    keywords: [go, walk, drive, head, return, come back]
    role: navigation
    kind: moving
  open_gate:
    description: open a gate or a door
    params: [{name: gate, types: [gate]}]
    keywords: [open, let out, unlatch]
    kind: handling
  close_gate:
    description: close a gate or a door
    params: [{name: gate, types: [gate]}]
    keywords: [close, shut, latch, lock up]
    kind: handling
  pick_up:
    description: pick up a tool or some produce
    params: [{name: thing, types: [produce, tool]}]
    keywords: [pick up, take, get, grab, fetch, collect, gather, harvest, pick]
    kind: handling
  drop:
    description: put down what the robot carries at a place
    params: [{name: thing, types: [produce, tool]}, {name: place, types: [place]}]
    keywords: [put, drop, leave, store, unload, stack]
    kind: handling
  give:
    description: give what the robot carries to a person
    params: [{name: thing, types: [produce, tool]}, {name: person, types: [person]}]
    keywords: [give, hand, bring, deliver, pass]
    kind: handling
  feed:
    description: feed an animal with some produce
    params: [{name: animal, types: [animal]}, {name: food, types: [produce]}]
    keywords: [feed]
    kind: tending
  water:
    description: water a field or give an animal water
    params: [{name: what, types: [field, animal]}]
    keywords: [water, give water]
    kind: tending
  herd:
    description: drive animals into a place
    params: [{name: animal, types: [animal]}, {name: place, types: [place]}]
    keywords: [herd, round up, move, bring in, drive, put]
    kind: moving
  milk:
    description: milk the cows
    params: [{name: animal, types: [animal]}]
    keywords: [milk]
    kind: tending
  check:
    description: check on an animal or a field
    params: [{name: what, types: [animal, field]}]
    keywords: [check, check on, look at, inspect, count]
    kind: tending
  tell:
    description: tell a person something
    params: [{name: person, types: [person]}, {name: message, types: [text]}]
    keywords: [tell, say, let know, remind, warn, ask, thank, greet]
    kind: talking
examples:
  - command: Collect the eggs from the coop.
    actions: 'go(coop) pick_up(basket) pick_up(eggs)'
  - command: Tell the farmer the cows are in the barn.
    actions: 'tell(farmer, "The cows are in the barn.")'
  - command: Let the sheep out into the pasture.
    actions: 'open_gate(pasture_gate) herd(sheep, pasture)'
  - command: Feed the chickens.
    actions: 'pick_up(feed) go(coop) feed(chickens, feed)'
  - command: Bring the milk to the farmhouse.
    actions: 'pick_up(milk) go(farmhouse) drop(milk, farmhouse)'
"""


def write_domain(tmp_path: Path, text: str) -> Path:
    """A domain file's `text` written to `tmp_path`, named after its domain; the YAML file's path."""
    name = next(line.split(":", 1)[1].strip() for line in text.splitlines() if line.startswith("name:"))
    path = tmp_path / f"{name}.yaml"
    path.write_text(text, encoding="utf-8")
    return path
