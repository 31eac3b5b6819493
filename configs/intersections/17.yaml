# Intersection 17 of `python -m tools.make_intersections --count 20 --seed 0`: 4 arms of 351.6 m, 2 lane(s), 40 km/h, actuated signal (green 32 s, layout incoming).
network: 17.net.xml
origin: B1A1
destination: A1B3
speed_limit: 11.11
background:
- origin: B1A1
  destination: A1B2
  veh_per_hour: 112.1
- origin: B1A1
  destination: A1B3
  veh_per_hour: 142.1
- origin: B1A1
  destination: A1B4
  veh_per_hour: 154.1
- origin: B2A1
  destination: A1B1
  veh_per_hour: 137.8
- origin: B2A1
  destination: A1B3
  veh_per_hour: 159.9
- origin: B2A1
  destination: A1B4
  veh_per_hour: 128.0
- origin: B3A1
  destination: A1B1
  veh_per_hour: 119.4
- origin: B3A1
  destination: A1B2
  veh_per_hour: 93.0
- origin: B3A1
  destination: A1B4
  veh_per_hour: 84.4
- origin: B4A1
  destination: A1B1
  veh_per_hour: 154.3
- origin: B4A1
  destination: A1B2
  veh_per_hour: 154.4
- origin: B4A1
  destination: A1B3
  veh_per_hour: 79.3
