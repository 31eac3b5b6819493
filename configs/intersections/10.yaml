# Intersection 10 of `python -m tools.make_intersections --count 20 --seed 0`: 3 arms of 247.7 m, 1 lane(s), 50 km/h, static signal (green 30 s, layout incoming).
network: 10.net.xml
origin: B1A1
destination: A1B2
speed_limit: 13.89
background:
- origin: B1A1
  destination: A1B2
  veh_per_hour: 113.4
- origin: B1A1
  destination: A1B3
  veh_per_hour: 181.6
- origin: B2A1
  destination: A1B1
  veh_per_hour: 63.0
- origin: B2A1
  destination: A1B3
  veh_per_hour: 156.3
- origin: B3A1
  destination: A1B1
  veh_per_hour: 168.4
- origin: B3A1
  destination: A1B2
  veh_per_hour: 169.9
