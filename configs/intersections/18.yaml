# Intersection 18 of `python -m tools.make_intersections --count 20 --seed 0`: 4 arms of 403.2 m, 2 lane(s), 30 km/h, static signal (green 32 s, layout incoming).
network: 18.net.xml
origin: B1A1
destination: A1B3
speed_limit: 8.33
background:
- origin: B1A1
  destination: A1B2
  veh_per_hour: 134.5
- origin: B1A1
  destination: A1B3
  veh_per_hour: 190.5
- origin: B1A1
  destination: A1B4
  veh_per_hour: 108.2
- origin: B2A1
  destination: A1B1
  veh_per_hour: 74.7
- origin: B2A1
  destination: A1B3
  veh_per_hour: 181.5
- origin: B2A1
  destination: A1B4
  veh_per_hour: 184.2
- origin: B3A1
  destination: A1B1
  veh_per_hour: 57.2
- origin: B3A1
  destination: A1B2
  veh_per_hour: 79.7
- origin: B3A1
  destination: A1B4
  veh_per_hour: 145.4
- origin: B4A1
  destination: A1B1
  veh_per_hour: 168.3
- origin: B4A1
  destination: A1B2
  veh_per_hour: 141.0
- origin: B4A1
  destination: A1B3
  veh_per_hour: 78.7
