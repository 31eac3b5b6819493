# Intersection 02 of `python -m tools.make_intersections --count 20 --seed 0`: 4 arms of 221.8 m, 2 lane(s), 60 km/h, actuated signal (green 27 s, layout incoming).
network: 02.net.xml
origin: B1A1
destination: A1B3
speed_limit: 16.67
background:
- origin: B1A1
  destination: A1B2
  veh_per_hour: 72.5
- origin: B1A1
  destination: A1B3
  veh_per_hour: 117.6
- origin: B1A1
  destination: A1B4
  veh_per_hour: 169.4
- origin: B2A1
  destination: A1B1
  veh_per_hour: 84.6
- origin: B2A1
  destination: A1B3
  veh_per_hour: 57.8
- origin: B2A1
  destination: A1B4
  veh_per_hour: 110.7
- origin: B3A1
  destination: A1B1
  veh_per_hour: 79.8
- origin: B3A1
  destination: A1B2
  veh_per_hour: 63.6
- origin: B3A1
  destination: A1B4
  veh_per_hour: 137.0
- origin: B4A1
  destination: A1B1
  veh_per_hour: 94.8
- origin: B4A1
  destination: A1B2
  veh_per_hour: 150.8
- origin: B4A1
  destination: A1B3
  veh_per_hour: 79.9
