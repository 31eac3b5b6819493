# Intersection 14 of `python -m tools.make_intersections --count 20 --seed 0`: 5 arms of 195.6 m, 2 lane(s), 40 km/h, static signal (green 23 s, layout incoming).
network: 14.net.xml
origin: B1A1
destination: A1B3
speed_limit: 11.11
background:
- origin: B1A1
  destination: A1B2
  veh_per_hour: 96.9
- origin: B1A1
  destination: A1B3
  veh_per_hour: 157.4
- origin: B1A1
  destination: A1B4
  veh_per_hour: 185.2
- origin: B1A1
  destination: A1B5
  veh_per_hour: 101.3
- origin: B2A1
  destination: A1B1
  veh_per_hour: 85.8
- origin: B2A1
  destination: A1B3
  veh_per_hour: 173.3
- origin: B2A1
  destination: A1B4
  veh_per_hour: 137.7
- origin: B2A1
  destination: A1B5
  veh_per_hour: 121.5
- origin: B3A1
  destination: A1B1
  veh_per_hour: 88.4
- origin: B3A1
  destination: A1B2
  veh_per_hour: 60.9
- origin: B3A1
  destination: A1B4
  veh_per_hour: 52.7
- origin: B3A1
  destination: A1B5
  veh_per_hour: 137.0
- origin: B4A1
  destination: A1B1
  veh_per_hour: 78.7
- origin: B4A1
  destination: A1B2
  veh_per_hour: 196.3
- origin: B4A1
  destination: A1B3
  veh_per_hour: 66.1
- origin: B4A1
  destination: A1B5
  veh_per_hour: 117.8
- origin: B5A1
  destination: A1B1
  veh_per_hour: 109.2
- origin: B5A1
  destination: A1B2
  veh_per_hour: 84.8
- origin: B5A1
  destination: A1B3
  veh_per_hour: 162.3
- origin: B5A1
  destination: A1B4
  veh_per_hour: 146.6
