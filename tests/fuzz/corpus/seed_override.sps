#set speed=4.0rad/s
param speed = 4.2 rad/s
