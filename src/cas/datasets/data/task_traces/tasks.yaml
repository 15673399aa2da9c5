# One task description per Task Traces category, in the style of the paper's summarization prompt
# ("You are home and the phone rings. ..."). Written by the CAS project maintainers: the original task
# texts of the Task Traces interface are not public. Used by the summarization step for the home
# reference set and for imported Task Traces files.
Alarm: You are home and it is time for your roommate to wake up, but they are still asleep in the bedroom.
Announcement: You are home and dinner is ready; everyone in the house should know.
Answer Door: You are home and someone rings the doorbell at the front door.
Answer Question: You are home and a guest asks you a question about the house.
Ask About Day: You are home in the evening and your roommate has just come back from work.
Declutter: You are home and toys and other things are lying around where they do not belong.
Delivery: You are home and someone in the house needs something brought to them.
Dust: You are home and the furniture has become dusty.
Farewell: You are home and your guests are about to leave.
Find: You are home and someone has lost something in the house.
Get Mail: You are home and the mail has been delivered at the entrance.
Greeting: You are home and guests are arriving at the front door.
Groceries: You are home and someone has come back from shopping with groceries.
Patrol: You are home alone at night and want to make sure the house is safe.
Phone: You are home and the phone rings. The person on the other end of the line asks to speak to your roommate.
Storytelling: You are home and your nephew wants to hear a story before bed.
Turn on Lights: You are home, it is getting dark and the rooms are dark.
Vacuum: You are home and the floor of a room is dirty.
