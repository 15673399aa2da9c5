# Home-domain example pool (`home-examples`): commands and the critical-action programs a person would
# write for them, in the `home` domain (src/cas/domain/data/home.yaml).
#
# Written by the CAS project maintainers, not crowdsourced: no Task Traces worker or other study
# participant wrote any of these. They exist as retrieval and fine-tuning data for the home domain
# (a pool of worked examples for the prompt, `--examples home-examples`, and training pairs), and were
# written independently of the home reference set (home_reference.yaml), which is evaluation data: a
# test checks that no command here equals one of its commands or one of home.yaml's worked examples.
#
# Conventions (as in home.yaml's worked examples and the critical-action reduction, cas.datasets.eup):
# - only the key steps: a move or approach is left out when a later action on the same target implies
#   it (`grab(phone) deliver(phone, roommate)`, no `approach(roommate)`); a room the command names is
#   kept as `move_to(room)`; opening a container is written when the command mentions it or the item
#   needs it (a drink from the fridge);
# - `say`/`ask` carry short natural speech, not the command repeated;
# - entities the command implies but does not name are filled in from the domain ("a drink" -> soda,
#   "the package" -> mail, "my bedroom" -> master_bedroom, "the guests" -> guest_1);
# - every program runs in the home PDDL model (home.pddl) without an impossible step; steps a planner
#   fills in (walking to a room, opening the fridge) are allowed.
# Fields: id (unique), category (one of the 18 Task Traces categories), command, actions.

examples:
  # Alarm
  - id: alarm-01
    category: Alarm
    command: "Turn off the alarm clock, it's been ringing for ages."
    actions: 'deactivate(clock)'
  - id: alarm-02
    category: Alarm
    command: 'Could you silence that alarm in my bedroom?'
    actions: 'move_to(master_bedroom) deactivate(clock)'
  - id: alarm-03
    category: Alarm
    command: "Wake my roommate up, they're going to be late."
    actions: "approach(roommate) say(\"Good morning! Time to get up, you're going to be late.\")"
  - id: alarm-04
    category: Alarm
    command: 'Stop the alarm and then go wake up my roommate.'
    actions: "deactivate(clock) approach(roommate) say(\"Wake up, it's morning!\")"
  - id: alarm-05
    category: Alarm
    command: "It's seven o'clock: switch on the bedroom lamp and tell my roommate to get up."
    actions: "activate(bedroom_lamp) approach(roommate) say(\"It's seven o'clock, time to get up.\")"
  - id: alarm-06
    category: Alarm
    command: 'Turn the alarm off now and set it again for tomorrow.'
    actions: 'deactivate(clock) activate(clock)'
  - id: alarm-07
    category: Alarm
    command: 'My roommate overslept. Go to their room, turn on the light and wake them.'
    actions: 'move_to(bedroom) activate(bedroom_lamp) approach(roommate) say("Rise and shine, you overslept!")'
  - id: alarm-08
    category: Alarm
    command: 'Ask my roommate whether they want me to turn off the alarm.'
    actions: 'approach(roommate) ask("Shall I turn off the alarm?")'
  - id: alarm-09
    category: Alarm
    command: 'Bring my roommate a glass of water and wake them gently.'
    actions: 'grab(water) deliver(water, roommate) say("Good morning, here is some water.")'
  - id: alarm-10
    category: Alarm
    command: "Switch the bedroom light on, wait a moment, then tell my roommate it's time to get up."
    actions: "activate(bedroom_lamp) wait() approach(roommate) say(\"It's time to get up.\")"
  # Announcement
  - id: announcement-01
    category: Announcement
    command: 'Let everyone know the movie is starting in the living room.'
    actions: 'move_to(living_room) say("The movie is starting!")'
  - id: announcement-02
    category: Announcement
    command: "Announce in the hallway that we're leaving in five minutes."
    actions: "move_to(hallway) say(\"We're leaving in five minutes!\")"
  - id: announcement-03
    category: Announcement
    command: 'Please tell my roommate and my friend that lunch is served.'
    actions: 'approach(roommate) say("Lunch is served.") approach(friend) say("Lunch is served.")'
  - id: announcement-04
    category: Announcement
    command: 'Go to the kitchen and shout that the pizza is here.'
    actions: 'move_to(kitchen) say("The pizza is here!")'
  - id: announcement-05
    category: Announcement
    command: 'Inform the guests that the party will move to the garage.'
    actions: 'approach(guest_1) say("The party is moving to the garage.")'
  - id: announcement-06
    category: Announcement
    command: "Remind my nephew that it's bedtime."
    actions: "approach(nephew) say(\"It's bedtime!\")"
  - id: announcement-07
    category: Announcement
    command: 'Let the people in the living room know that dessert is on the kitchen table.'
    actions: 'move_to(living_room) say("Dessert is on the kitchen table.")'
  - id: announcement-08
    category: Announcement
    command: 'Call everyone to the table for dinner, then turn off the lamp in the living room.'
    actions: 'move_to(living_room) say("Dinner time, everyone to the table!") deactivate(living_room_lamp)'
  - id: announcement-09
    category: Announcement
    command: 'Could you let my roommate know that their package arrived?'
    actions: 'approach(roommate) say("Your package has arrived.")'
  # Answer Door
  - id: answer-door-01
    category: Answer Door
    command: "Someone's knocking, could you get the door?"
    actions: 'open(front_door)'
  - id: answer-door-02
    category: Answer Door
    command: 'The doorbell rang. Open the front door and see who it is.'
    actions: 'open(front_door) ask("Hello, who is it?")'
  - id: answer-door-03
    category: Answer Door
    command: 'Answer the door and take the package from the courier.'
    actions: 'open(front_door) receive(mail)'
  - id: answer-door-04
    category: Answer Door
    command: 'Open the door for my friend and invite them in.'
    actions: 'open(front_door) approach(friend) say("Come on in!")'
  - id: answer-door-05
    category: Answer Door
    command: 'Someone is at the back door, let them in.'
    actions: 'open(back_door)'
  - id: answer-door-06
    category: Answer Door
    command: 'Go to the entrance, open up and ask the visitor what they need.'
    actions: 'move_to(entrance) open(front_door) ask("How can I help you?")'
  - id: answer-door-07
    category: Answer Door
    command: 'Answer the door, sign for the package and put it on the desk.'
    actions: 'open(front_door) receive(mail) place(mail, desk)'
  - id: answer-door-08
    category: Answer Door
    command: 'Open the front door, wait for the delivery and close it afterwards.'
    actions: 'open(front_door) wait() close(front_door)'
  - id: answer-door-09
    category: Answer Door
    command: "Tell whoever is at the door that we're not interested, then shut it."
    actions: "open(front_door) say(\"Sorry, we're not interested.\") close(front_door)"
  # Answer Question
  - id: answer-question-01
    category: Answer Question
    command: 'The guest wants to know where the bathroom is. Tell them.'
    actions: 'approach(guest_1) say("The bathroom is at the end of the hallway.")'
  - id: answer-question-02
    category: Answer Question
    command: "My friend is asking what's for dinner; let them know it's lasagna."
    actions: "approach(friend) say(\"We're having lasagna for dinner.\")"
  - id: answer-question-03
    category: Answer Question
    command: 'A visitor asked if they can park in the garage. Tell them yes.'
    actions: 'approach(guest_1) say("Yes, you can park in the garage.")'
  - id: answer-question-04
    category: Answer Question
    command: 'Guest two wants to know where the snacks are. Tell them and open the cupboard for them.'
    actions: 'approach(guest_2) say("The snacks are in the kitchen cabinets.") open(kitchen_cabinets)'
  - id: answer-question-05
    category: Answer Question
    command: 'Ask the guest what they would like to know.'
    actions: 'approach(guest_1) ask("What would you like to know?")'
  - id: answer-question-06
    category: Answer Question
    command: "If my nephew asks where his toy elephant is, tell him it's in the bedroom."
    actions: 'approach(nephew) say("Your toy elephant is in the bedroom.")'
  - id: answer-question-07
    category: Answer Question
    command: 'Look at the clock and tell the guests what time it is.'
    actions: "find(clock) approach(guest_1) say(\"It's eight o'clock.\")"
  - id: answer-question-08
    category: Answer Question
    command: "Guest three is asking whether there's anything to drink. Offer them a soda."
    actions: 'grab(soda) deliver(soda, guest_3) say("Yes, here is a soda.")'
  # Ask About Day
  - id: ask-about-day-01
    category: Ask About Day
    command: 'My roommate just got home. Ask them how their day was.'
    actions: 'approach(roommate) ask("How was your day?")'
  - id: ask-about-day-02
    category: Ask About Day
    command: 'Go say hi to my roommate and ask if work went okay.'
    actions: 'approach(roommate) say("Hi!") ask("Did work go okay today?")'
  - id: ask-about-day-03
    category: Ask About Day
    command: "When my flatmate comes in, greet them and ask whether they're hungry."
    actions: 'approach(roommate) say("Welcome home!") ask("Are you hungry?")'
  - id: ask-about-day-04
    category: Ask About Day
    command: 'Ask my nephew how school was today.'
    actions: 'approach(nephew) ask("How was school today?")'
  - id: ask-about-day-05
    category: Ask About Day
    command: 'Bring roommate one a soda and ask how their day went.'
    actions: 'grab(soda) deliver(soda, roommate_1) ask("How did your day go?")'
  - id: ask-about-day-06
    category: Ask About Day
    command: 'Ask my friend whether they had a good trip.'
    actions: 'approach(friend) ask("Did you have a good trip?")'
  - id: ask-about-day-07
    category: Ask About Day
    command: 'Welcome my roommate back and ask about their day and whether they want leftovers.'
    actions: 'approach(roommate) say("Welcome back!") ask("How was your day? Would you like some leftovers?")'
  - id: ask-about-day-08
    category: Ask About Day
    command: 'Find my roommate in their room and ask if they need anything.'
    actions: 'move_to(bedroom) approach(roommate) ask("Do you need anything?")'
  # Declutter
  - id: declutter-01
    category: Declutter
    command: 'Put the toy elephant away in the living room cabinets.'
    actions: 'grab(toy_elephant) open(living_room_cabinets) place(toy_elephant, living_room_cabinets) close(living_room_cabinets)'
  - id: declutter-02
    category: Declutter
    command: 'Pick up the rubber duck from the bathroom and put it on the bedside table.'
    actions: 'move_to(bathroom) grab(rubber_duck) place(rubber_duck, bedside_table)'
  - id: declutter-03
    category: Declutter
    command: 'Put the clean dishes away in the cupboard.'
    actions: 'grab(clean_dishes) open(kitchen_cabinets) place(clean_dishes, kitchen_cabinets) close(kitchen_cabinets)'
  - id: declutter-04
    category: Declutter
    command: 'Put the apple and the banana from the counter in the fridge.'
    actions: 'open(refrigerator) grab(apple) place(apple, refrigerator) grab(banana) place(banana, refrigerator)'
  - id: declutter-05
    category: Declutter
    command: 'Clear the coffee table: take the phone to the desk.'
    actions: 'grab(phone) place(phone, desk)'
  - id: declutter-06
    category: Declutter
    command: 'Pick up my keys and put them in the living room cabinet.'
    actions: 'grab(keys) open(living_room_cabinets) place(keys, living_room_cabinets)'
  - id: declutter-07
    category: Declutter
    command: 'Tidy the bathroom; the rubber duck belongs in the bedroom.'
    actions: 'grab(rubber_duck) place(rubber_duck, bedroom)'
  - id: declutter-08
    category: Declutter
    command: 'The broom is in the way, stand it in the hallway.'
    actions: 'grab(broom) place(broom, hallway)'
  - id: declutter-09
    category: Declutter
    command: 'Move the candy from the living room into the kitchen cabinets and close them.'
    actions: 'grab(candy) open(kitchen_cabinets) place(candy, kitchen_cabinets) close(kitchen_cabinets)'
  - id: declutter-10
    category: Declutter
    command: 'My nephew left his basketball with me. Take it and put it back in the garage.'
    actions: 'approach(user) receive(basketball) place(basketball, garage)'
  # Delivery
  - id: delivery-01
    category: Delivery
    command: 'Grab me a drink, would you?'
    actions: 'open(refrigerator) grab(soda) deliver(soda, user)'
  - id: delivery-02
    category: Delivery
    command: "I'm thirsty."
    actions: 'grab(water) deliver(water, user)'
  - id: delivery-03
    category: Delivery
    command: 'Take the cake to the living room.'
    actions: 'grab(cake) deliver(cake, living_room)'
  - id: delivery-04
    category: Delivery
    command: 'Bring my friend an apple from the counter.'
    actions: 'grab(apple) deliver(apple, friend)'
  - id: delivery-05
    category: Delivery
    command: 'Could you hand my roommate their phone?'
    actions: 'grab(phone) deliver(phone, roommate)'
  - id: delivery-06
    category: Delivery
    command: 'Get some popcorn from the cupboard and bring it to the guests.'
    actions: 'open(kitchen_cabinets) grab(popcorn) deliver(popcorn, guest_1)'
  - id: delivery-07
    category: Delivery
    command: 'My nephew wants a snack, give him some crackers.'
    actions: 'grab(crackers) deliver(crackers, nephew)'
  - id: delivery-08
    category: Delivery
    command: 'Carry the pie from the fridge to the dining table.'
    actions: 'open(refrigerator) grab(pie) deliver(pie, table)'
  - id: delivery-09
    category: Delivery
    command: 'Fetch my car keys and take them to the garage.'
    actions: 'grab(keys) deliver(keys, garage)'
  - id: delivery-10
    category: Delivery
    command: 'Serve chips and a soda to the guests.'
    actions: 'grab(chips) deliver(chips, guest_1) grab(soda) deliver(soda, guest_1)'
  - id: delivery-11
    category: Delivery
    command: "I'm starving. Are there any leftovers? Bring them to me."
    actions: 'grab(leftovers) deliver(leftovers, user)'
  - id: delivery-12
    category: Delivery
    command: 'Bring me some chips, then vacuum the living room.'
    actions: 'grab(chips) deliver(chips, user) vacuum(living_room)'
  # Dust
  - id: dust-01
    category: Dust
    command: 'The desk is dusty; wipe it down.'
    actions: 'wipe(desk)'
  - id: dust-02
    category: Dust
    command: 'Grab a rag and dust the coffee table.'
    actions: 'grab(rag) wipe(coffee_table)'
  - id: dust-03
    category: Dust
    command: 'Please polish the vanity in my bedroom.'
    actions: 'move_to(master_bedroom) wipe(vanity)'
  - id: dust-04
    category: Dust
    command: 'Clean the kitchen counter and the table.'
    actions: 'wipe(countertop) wipe(table)'
  - id: dust-05
    category: Dust
    command: 'Dust the end table and the coffee table in the living room.'
    actions: 'move_to(living_room) wipe(end_table) wipe(coffee_table)'
  - id: dust-06
    category: Dust
    command: "Could you wipe the bedside table? It's covered in dust."
    actions: 'wipe(bedside_table)'
  - id: dust-07
    category: Dust
    command: 'Take the cloth from the cupboard, clean the kitchen cabinets and put the cloth back.'
    actions: 'open(kitchen_cabinets) grab(rag) wipe(kitchen_cabinets) place(rag, kitchen_cabinets)'
  - id: dust-08
    category: Dust
    command: 'Give the living room cabinets a good dusting.'
    actions: 'wipe(living_room_cabinets)'
  - id: dust-09
    category: Dust
    command: 'Scrub the table with a rag, then leave the rag on the countertop.'
    actions: 'grab(rag) wipe(table) place(rag, countertop)'
  # Farewell
  - id: farewell-01
    category: Farewell
    command: 'My guests are leaving. Say goodbye for me.'
    actions: 'approach(guest_1) say("Goodbye, thanks for coming!")'
  - id: farewell-02
    category: Farewell
    command: 'See my friend out: open the front door and say bye.'
    actions: 'open(front_door) approach(friend) say("Bye, see you soon!")'
  - id: farewell-03
    category: Farewell
    command: 'Walk the visitors to the door and thank them for coming.'
    actions: 'approach(guest_1) open(front_door) say("Thank you for coming, goodbye!")'
  - id: farewell-04
    category: Farewell
    command: 'Hand my friend their keys and wish them a safe trip home.'
    actions: 'grab(keys) deliver(keys, friend) say("Have a safe trip home!")'
  - id: farewell-05
    category: Farewell
    command: 'Tell guest four and guest five goodbye.'
    actions: 'approach(guest_4) say("Goodbye!") approach(guest_5) say("Goodbye!")'
  - id: farewell-06
    category: Farewell
    command: 'Once the guests have left, close the front door.'
    actions: 'wait() close(front_door)'
  - id: farewell-07
    category: Farewell
    command: 'Ask my friend if they want to take some leftovers home, then say goodbye.'
    actions: 'approach(friend) ask("Would you like to take some leftovers home?") say("Goodbye!")'
  - id: farewell-08
    category: Farewell
    command: 'Give the guest some cake to take home and see them off at the back door.'
    actions: 'grab(cake) deliver(cake, guest_1) open(back_door) say("Goodbye, enjoy the cake!")'
  - id: farewell-09
    category: Farewell
    command: 'Turn off the lights in the living room once the guests have gone.'
    actions: 'wait() deactivate(living_room_lamp)'
  # Find
  - id: find-01
    category: Find
    command: "I can't find my keys anywhere."
    actions: 'find(keys)'
  - id: find-02
    category: Find
    command: "Where's my phone? Can you look for it?"
    actions: 'find(phone)'
  - id: find-03
    category: Find
    command: 'Search the garage for the broom.'
    actions: 'move_to(garage) find(broom)'
  - id: find-04
    category: Find
    command: 'Locate the toy elephant and bring it to my nephew.'
    actions: 'grab(toy_elephant) deliver(toy_elephant, nephew)'
  - id: find-05
    category: Find
    command: "Look for my friend, I think they're in the garage."
    actions: 'move_to(garage) find(friend)'
  - id: find-06
    category: Find
    command: 'Check whether the car keys are in the living room.'
    actions: 'move_to(living_room) find(keys)'
  - id: find-07
    category: Find
    command: 'Help my nephew find his rubber duck.'
    actions: 'find(rubber_duck) approach(nephew) say("I found your rubber duck in the bathroom.")'
  - id: find-08
    category: Find
    command: 'Find the basketball and tell me where it was.'
    actions: 'find(basketball) approach(user) say("The basketball was in the garage.")'
  - id: find-09
    category: Find
    command: "See if there's any cake left in the fridge."
    actions: 'open(refrigerator) find(cake)'
  - id: find-10
    category: Find
    command: 'Search the bedroom and the bathroom for the toy elephant.'
    actions: 'move_to(bedroom) move_to(bathroom) find(toy_elephant)'
  # Get Mail
  - id: get-mail-01
    category: Get Mail
    command: 'Check if the post has arrived at the entrance.'
    actions: 'move_to(entrance) find(mail)'
  - id: get-mail-02
    category: Get Mail
    command: "Could you bring me today's mail?"
    actions: 'grab(mail) deliver(mail, user)'
  - id: get-mail-03
    category: Get Mail
    command: 'Pick up the letters by the front door and put them on my desk.'
    actions: 'grab(mail) place(mail, desk)'
  - id: get-mail-04
    category: Get Mail
    command: 'Collect the mail and give it to my roommate.'
    actions: 'grab(mail) deliver(mail, roommate)'
  - id: get-mail-05
    category: Get Mail
    command: "The mail's here. Put it on the kitchen table."
    actions: 'grab(mail) place(mail, table)'
  - id: get-mail-06
    category: Get Mail
    command: 'Go to the entryway, get the package and take it to the living room.'
    actions: 'move_to(entrance) grab(mail) deliver(mail, living_room)'
  - id: get-mail-07
    category: Get Mail
    command: 'Fetch the post and leave it on the coffee table for me.'
    actions: 'grab(mail) place(mail, coffee_table)'
  - id: get-mail-08
    category: Get Mail
    command: "Get the mail and tell my roommate there's a letter for them."
    actions: "grab(mail) deliver(mail, roommate) say(\"There's a letter for you.\")"
  - id: get-mail-09
    category: Get Mail
    command: 'Open the front door, grab the mail and close the door behind you.'
    actions: 'open(front_door) grab(mail) close(front_door)'
  # Greeting
  - id: greeting-01
    category: Greeting
    command: 'Our guests are here! Go welcome them.'
    actions: 'approach(guest_1) say("Welcome, come on in!")'
  - id: greeting-02
    category: Greeting
    command: 'Open the door for the visitors and greet them.'
    actions: 'open(front_door) approach(guest_1) say("Hello, welcome!")'
  - id: greeting-03
    category: Greeting
    command: 'Say hello to my friend.'
    actions: 'approach(friend) say("Hello!")'
  - id: greeting-04
    category: Greeting
    command: 'Greet guest two and offer them a drink.'
    actions: 'approach(guest_2) say("Hi, welcome!") ask("Would you like a drink?")'
  - id: greeting-05
    category: Greeting
    command: 'Let guest three in and tell them everyone is in the living room.'
    actions: 'open(front_door) approach(guest_3) say("Welcome! Everyone is in the living room.")'
  - id: greeting-06
    category: Greeting
    command: 'Welcome my nephew home and ask him if he wants a snack.'
    actions: 'approach(nephew) say("Welcome home!") ask("Do you want a snack?")'
  - id: greeting-07
    category: Greeting
    command: 'Light the living room before the guests arrive, then wait by the door.'
    actions: 'activate(living_room_lamp) move_to(entrance) wait()'
  - id: greeting-08
    category: Greeting
    command: 'Greet guest six at the front door and tell them to make themselves at home.'
    actions: 'open(front_door) approach(guest_6) say("Welcome! Make yourself at home.")'
  - id: greeting-09
    category: Greeting
    command: 'Say hi to everyone in the living room from me, please.'
    actions: 'move_to(living_room) say("Hi everyone, welcome!")'
  # Groceries
  - id: groceries-01
    category: Groceries
    command: 'Help me bring in the groceries from the car.'
    actions: 'open(car) grab(groceries) deliver(groceries, kitchen)'
  - id: groceries-02
    category: Groceries
    command: 'Leave the groceries on the counter for now.'
    actions: 'grab(groceries) place(groceries, countertop)'
  - id: groceries-03
    category: Groceries
    command: "I'm back from shopping, take the bags from me and put them in the kitchen."
    actions: 'approach(user) receive(groceries) place(groceries, kitchen)'
  - id: groceries-04
    category: Groceries
    command: 'Unload the groceries from the car, shut it and set them on the counter.'
    actions: 'open(car) grab(groceries) close(car) place(groceries, countertop)'
  - id: groceries-05
    category: Groceries
    command: 'My roommate is holding the groceries; take them and store them in the refrigerator.'
    actions: 'approach(roommate) receive(groceries) open(refrigerator) place(groceries, refrigerator) close(refrigerator)'
  - id: groceries-06
    category: Groceries
    command: 'Get the groceries out of the garage and put them in the cupboard.'
    actions: 'move_to(garage) grab(groceries) open(kitchen_cabinets) place(groceries, kitchen_cabinets)'
  - id: groceries-07
    category: Groceries
    command: 'Could you carry the shopping to the kitchen table?'
    actions: 'grab(groceries) deliver(groceries, table)'
  - id: groceries-08
    category: Groceries
    command: "Unpack the groceries and tell me when you're done."
    actions: 'grab(groceries) place(groceries, countertop) approach(user) say("The groceries are put away.")'
  - id: groceries-09
    category: Groceries
    command: 'My friend brought groceries; go and take them from her.'
    actions: 'approach(friend) receive(groceries)'
  # Patrol
  - id: patrol-01
    category: Patrol
    command: 'Do a round of the house before bed.'
    actions: 'move_to(kitchen) move_to(living_room) move_to(garage) move_to(entrance)'
  - id: patrol-02
    category: Patrol
    command: 'Make sure the back door is closed.'
    actions: 'close(back_door)'
  - id: patrol-03
    category: Patrol
    command: 'Check the garage and lock the car.'
    actions: 'move_to(garage) close(car)'
  - id: patrol-04
    category: Patrol
    command: 'Lock up for the night: close the front door and the back door.'
    actions: 'close(front_door) close(back_door)'
  - id: patrol-05
    category: Patrol
    command: 'I heard a noise in the kitchen, could you check it out?'
    actions: 'move_to(kitchen)'
  - id: patrol-06
    category: Patrol
    command: 'Patrol the hallway and the entrance, then come back to me.'
    actions: 'move_to(hallway) move_to(entrance) approach(user)'
  - id: patrol-07
    category: Patrol
    command: 'Turn off all the lights and make sure the doors are shut.'
    actions: 'deactivate(living_room_lamp) deactivate(bedroom_lamp) deactivate(master_bedroom_lamp) close(front_door) close(back_door)'
  - id: patrol-08
    category: Patrol
    command: 'Go check the bedroom and tell me if everything is fine.'
    actions: 'move_to(bedroom) approach(user) say("Everything is fine in the bedroom.")'
  - id: patrol-09
    category: Patrol
    command: 'Keep watch by the front door for a while.'
    actions: 'move_to(entrance) wait()'
  - id: patrol-10
    category: Patrol
    command: "Look around the living room and switch off the lamp if it's on."
    actions: 'move_to(living_room) deactivate(living_room_lamp)'
  - id: patrol-11
    category: Patrol
    command: "Switch off the lamp in my roommate's room; they're asleep."
    actions: 'deactivate(bedroom_lamp)'
  - id: patrol-12
    category: Patrol
    command: 'Before you lock up, turn the living room light off.'
    actions: 'deactivate(living_room_lamp) close(front_door)'
  # Phone
  - id: phone-01
    category: Phone
    command: 'The phone is ringing, can you pick it up?'
    actions: 'grab(phone)'
  - id: phone-02
    category: Phone
    command: "Answer the phone and ask who's calling."
    actions: "grab(phone) ask(\"Hello, who's calling?\")"
  - id: phone-03
    category: Phone
    command: "It's for my roommate: take the phone to them."
    actions: 'grab(phone) deliver(phone, roommate)'
  - id: phone-04
    category: Phone
    command: 'Pick up the telephone and tell them my roommate is out.'
    actions: 'grab(phone) say("Sorry, my roommate is not home right now.")'
  - id: phone-05
    category: Phone
    command: "Answer the call, then go tell roommate two it's for them."
    actions: "grab(phone) approach(roommate_2) say(\"There's a call for you.\")"
  - id: phone-06
    category: Phone
    command: 'Bring me my cellphone from the coffee table.'
    actions: 'grab(phone) deliver(phone, user)'
  - id: phone-07
    category: Phone
    command: "Turn off the phone, I don't want any calls tonight."
    actions: 'deactivate(phone)'
  - id: phone-08
    category: Phone
    command: "Someone's calling for my friend; ask them to hold and hand the phone to my friend."
    actions: 'grab(phone) say("Please hold on a moment.") deliver(phone, friend)'
  - id: phone-09
    category: Phone
    command: 'Switch my phone on and put it on the bedside table.'
    actions: 'activate(phone) grab(phone) place(phone, bedside_table)'
  - id: phone-10
    category: Phone
    command: 'Answer the phone, ask the caller to wait, and get my roommate.'
    actions: 'grab(phone) say("One moment, please.") wait() approach(roommate) say("The phone is for you.")'
  # Storytelling
  - id: storytelling-01
    category: Storytelling
    command: 'Read my nephew a bedtime story; he likes Paddington.'
    actions: 'approach(nephew) tell(paddington)'
  - id: storytelling-02
    category: Storytelling
    command: 'Tell my nephew the three little pigs.'
    actions: 'approach(nephew) tell(three_little_pigs)'
  - id: storytelling-03
    category: Storytelling
    command: 'Go to the bedroom and read Cinderella.'
    actions: 'move_to(bedroom) tell(cinderella)'
  - id: storytelling-04
    category: Storytelling
    command: 'Ask my nephew which story he wants, then read him Snow White.'
    actions: 'approach(nephew) ask("Which story would you like?") tell(snow_white)'
  - id: storytelling-05
    category: Storytelling
    command: 'Could you narrate Great Expectations for my roommate?'
    actions: 'approach(roommate) tell(great_expectations)'
  - id: storytelling-06
    category: Storytelling
    command: 'Turn on the bedroom lamp and read The Lord of the Rings to my nephew.'
    actions: 'activate(bedroom_lamp) approach(nephew) tell(lord_of_the_rings)'
  - id: storytelling-07
    category: Storytelling
    command: 'Story time! Hamlet for my friend, please.'
    actions: 'approach(friend) tell(hamlet)'
  - id: storytelling-08
    category: Storytelling
    command: 'After reading Paddington to my nephew, switch off the bedroom light and say good night.'
    actions: 'approach(nephew) tell(paddington) deactivate(bedroom_lamp) say("Good night!")'
  - id: storytelling-09
    category: Storytelling
    command: 'Recite Snow White in the living room for the guests.'
    actions: 'move_to(living_room) tell(snow_white)'
  # Turn on Lights
  - id: turn-on-lights-01
    category: Turn on Lights
    command: "It's getting dark in here."
    actions: 'activate(living_room_lamp)'
  - id: turn-on-lights-02
    category: Turn on Lights
    command: 'Turn on the lamp in my bedroom.'
    actions: 'activate(master_bedroom_lamp)'
  - id: turn-on-lights-03
    category: Turn on Lights
    command: 'Switch on all the lights, please.'
    actions: 'activate(living_room_lamp) activate(bedroom_lamp) activate(master_bedroom_lamp)'
  - id: turn-on-lights-04
    category: Turn on Lights
    command: "Light up my roommate's room."
    actions: 'activate(bedroom_lamp)'
  - id: turn-on-lights-05
    category: Turn on Lights
    command: "I can't see a thing in the living room."
    actions: 'activate(living_room_lamp)'
  - id: turn-on-lights-06
    category: Turn on Lights
    command: 'Turn the lights on in the bedroom and the living room.'
    actions: 'activate(bedroom_lamp) activate(living_room_lamp)'
  - id: turn-on-lights-07
    category: Turn on Lights
    command: 'Put the lamp by my bed on for me.'
    actions: 'activate(master_bedroom_lamp)'
  - id: turn-on-lights-08
    category: Turn on Lights
    command: 'Switch on the living room light and tell the guests they can come in.'
    actions: 'activate(living_room_lamp) approach(guest_1) say("You can come in now.")'
  - id: turn-on-lights-09
    category: Turn on Lights
    command: 'Turn off the living room lamp and turn on the one in the bedroom.'
    actions: 'deactivate(living_room_lamp) activate(bedroom_lamp)'
  - id: turn-on-lights-10
    category: Turn on Lights
    command: "It's too bright in here, turn the lights off in my bedroom."
    actions: 'deactivate(master_bedroom_lamp)'
  - id: turn-on-lights-11
    category: Turn on Lights
    command: "It's pitch black in my roommate's room."
    actions: 'activate(bedroom_lamp)'
  # Vacuum
  - id: vacuum-01
    category: Vacuum
    command: 'The kitchen floor is filthy.'
    actions: 'vacuum(kitchen)'
  - id: vacuum-02
    category: Vacuum
    command: 'Please hoover the living room.'
    actions: 'vacuum(living_room)'
  - id: vacuum-03
    category: Vacuum
    command: 'Vacuum my bedroom and then the bathroom.'
    actions: 'vacuum(master_bedroom) vacuum(bathroom)'
  - id: vacuum-04
    category: Vacuum
    command: 'Turn on the vacuum cleaner and clean the garage floor.'
    actions: 'activate(vacuum) vacuum(garage)'
  - id: vacuum-05
    category: Vacuum
    command: 'Sweep the entryway with the broom.'
    actions: 'grab(broom) vacuum(entrance)'
  - id: vacuum-06
    category: Vacuum
    command: "There are crumbs all over my roommate's room, clean them up."
    actions: 'vacuum(bedroom)'
  - id: vacuum-07
    category: Vacuum
    command: 'Vacuum the living room, then switch the vacuum off.'
    actions: 'vacuum(living_room) deactivate(vacuum)'
  - id: vacuum-08
    category: Vacuum
    command: 'Before the guests come, vacuum the entrance and the living room.'
    actions: 'vacuum(entrance) vacuum(living_room)'
  - id: vacuum-09
    category: Vacuum
    command: 'Mop the kitchen and the bathroom floors.'
    actions: 'vacuum(kitchen) vacuum(bathroom)'
  - id: vacuum-10
    category: Vacuum
    command: "Someone spilled chips in the living room; vacuum it up and tell me when it's done."
    actions: 'vacuum(living_room) approach(user) say("The living room is clean.")'
  - id: vacuum-11
    category: Vacuum
    command: "Stop the vacuum cleaner, it's too loud."
    actions: 'deactivate(vacuum)'
  - id: vacuum-12
    category: Vacuum
    command: 'Hoover the kitchen and afterwards bring my roommate a banana.'
    actions: 'vacuum(kitchen) grab(banana) deliver(banana, roommate)'
