# Intersection 08 of `python -m tools.make_intersections --count 20 --seed 0`: 5 arms of 206.3 m, 1 lane(s), 40 km/h, actuated signal (green 32 s, layout incoming).
network: 08.net.xml
origin: B1A1
destination: A1B3
speed_limit: 11.11
background:
- origin: B1A1
  destination: A1B2
  veh_per_hour: 140.3
- origin: B1A1
  destination: A1B3
  veh_per_hour: 194.4
- origin: B1A1
  destination: A1B4
  veh_per_hour: 60.8
- origin: B1A1
  destination: A1B5
  veh_per_hour: 125.0
- origin: B2A1
  destination: A1B1
  veh_per_hour: 161.6
- origin: B2A1
  destination: A1B3
  veh_per_hour: 76.6
- origin: B2A1
  destination: A1B4
  veh_per_hour: 108.2
- origin: B2A1
  destination: A1B5
  veh_per_hour: 59.4
- origin: B3A1
  destination: A1B1
  veh_per_hour: 158.9
- origin: B3A1
  destination: A1B2
  veh_per_hour: 63.2
- origin: B3A1
  destination: A1B4
  veh_per_hour: 109.3
- origin: B3A1
  destination: A1B5
  veh_per_hour: 181.0
- origin: B4A1
  destination: A1B1
  veh_per_hour: 120.8
- origin: B4A1
  destination: A1B2
  veh_per_hour: 186.9
- origin: B4A1
  destination: A1B3
  veh_per_hour: 164.9
- origin: B4A1
  destination: A1B5
  veh_per_hour: 187.3
- origin: B5A1
  destination: A1B1
  veh_per_hour: 69.1
- origin: B5A1
  destination: A1B2
  veh_per_hour: 61.0
- origin: B5A1
  destination: A1B3
  veh_per_hour: 60.5
- origin: B5A1
  destination: A1B4
  veh_per_hour: 180.3
