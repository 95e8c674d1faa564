# ramo::hal — CAN frame, CanBus transports, CiA 402 drives, skin codec.
