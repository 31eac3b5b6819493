# Intersection 01 of `python -m tools.make_intersections --count 20 --seed 0`: 5 arms of 449.2 m, 1 lane(s), 60 km/h, static signal (green 33 s, layout incoming).
network: 01.net.xml
origin: B1A1
destination: A1B3
speed_limit: 16.67
background:
- origin: B1A1
  destination: A1B2
  veh_per_hour: 153.3
- origin: B1A1
  destination: A1B3
  veh_per_hour: 108.3
- origin: B1A1
  destination: A1B4
  veh_per_hour: 70.3
- origin: B1A1
  destination: A1B5
  veh_per_hour: 158.2
- origin: B2A1
  destination: A1B1
  veh_per_hour: 128.8
- origin: B2A1
  destination: A1B3
  veh_per_hour: 96.5
- origin: B2A1
  destination: A1B4
  veh_per_hour: 122.9
- origin: B2A1
  destination: A1B5
  veh_per_hour: 183.4
- origin: B3A1
  destination: A1B1
  veh_per_hour: 190.1
- origin: B3A1
  destination: A1B2
  veh_per_hour: 103.7
- origin: B3A1
  destination: A1B4
  veh_per_hour: 135.7
- origin: B3A1
  destination: A1B5
  veh_per_hour: 98.3
- origin: B4A1
  destination: A1B1
  veh_per_hour: 139.1
- origin: B4A1
  destination: A1B2
  veh_per_hour: 100.7
- origin: B4A1
  destination: A1B3
  veh_per_hour: 108.7
- origin: B4A1
  destination: A1B5
  veh_per_hour: 183.5
- origin: B5A1
  destination: A1B1
  veh_per_hour: 84.1
- origin: B5A1
  destination: A1B2
  veh_per_hour: 143.5
- origin: B5A1
  destination: A1B3
  veh_per_hour: 62.6
- origin: B5A1
  destination: A1B4
  veh_per_hour: 174.9
