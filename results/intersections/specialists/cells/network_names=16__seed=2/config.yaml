name: intersections
seed: 2
scenario:
  lane_length: 500.0
  speed_limit: 13.88
  demand_veh_per_hour: 400.0
  turning:
    straight: 0.7
    left: 0.15
    right: 0.15
  preload:
  - 180.0
  - 220.0
  platoon:
    hdvs: 3
    headway: 2.0
    depart_speed: 0.0
    pattern: null
  step_length: 0.1
  signal:
    green: 30.0
    yellow: 3.0
  idm:
    accel: 3.0
    decel: 2.8
    tau: 1.0
    min_gap: 2.0
    delta: 4.0
    emergency_decel: 4.5
    speed_dev: 0.0
  vehicles:
    energy_preset: paper
    length: 5.0
    battery_capacity_wh: 35000.0
    battery_initial_charge: 0.5
    powertrain: electric
    emission_class: HBEFA4/PC_petrol_Euro-6ab
    fuel_heating_value_mj_per_kg: null
    grid_co2_g_per_kwh: 0.0
  corridor: null
  network: null
  route: null
  origin: null
  destination: null
  additional_files: []
  route_files: []
  background: []
  contexts: null
  networks:
  - name: '00'
    network: /work/exp20/configs/intersections/00.net.xml
    route: null
    origin: B1A1
    destination: A1B3
    additional_files: []
    route_files: []
    background:
    - origin: B1A1
      destination: A1B2
      veh_per_hour: 186.9
    - origin: B1A1
      destination: A1B3
      veh_per_hour: 141.0
    - origin: B1A1
      destination: A1B4
      veh_per_hour: 159.4
    - origin: B1A1
      destination: A1B5
      veh_per_hour: 131.5
    - origin: B2A1
      destination: A1B1
      veh_per_hour: 190.3
    - origin: B2A1
      destination: A1B3
      veh_per_hour: 172.4
    - origin: B2A1
      destination: A1B4
      veh_per_hour: 50.4
    - origin: B2A1
      destination: A1B5
      veh_per_hour: 178.6
    - origin: B3A1
      destination: A1B1
      veh_per_hour: 55.0
    - origin: B3A1
      destination: A1B2
      veh_per_hour: 159.4
    - origin: B3A1
      destination: A1B4
      veh_per_hour: 76.3
    - origin: B3A1
      destination: A1B5
      veh_per_hour: 179.5
    - origin: B4A1
      destination: A1B1
      veh_per_hour: 131.2
    - origin: B4A1
      destination: A1B2
      veh_per_hour: 95.0
    - origin: B4A1
      destination: A1B3
      veh_per_hour: 113.4
    - origin: B4A1
      destination: A1B5
      veh_per_hour: 54.2
    - origin: B5A1
      destination: A1B1
      veh_per_hour: 68.6
    - origin: B5A1
      destination: A1B2
      veh_per_hour: 150.6
    - origin: B5A1
      destination: A1B3
      veh_per_hour: 147.1
    - origin: B5A1
      destination: A1B4
      veh_per_hour: 142.3
    begin: 0.0
    speed_limit: 11.11
  - name: '01'
    network: /work/exp20/configs/intersections/01.net.xml
    route: null
    origin: B1A1
    destination: A1B3
    additional_files: []
    route_files: []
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
    begin: 0.0
    speed_limit: 16.67
  - name: '02'
    network: /work/exp20/configs/intersections/02.net.xml
    route: null
    origin: B1A1
    destination: A1B3
    additional_files: []
    route_files: []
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
    begin: 0.0
    speed_limit: 16.67
  - name: '03'
    network: /work/exp20/configs/intersections/03.net.xml
    route: null
    origin: B1A1
    destination: A1B2
    additional_files: []
    route_files: []
    background:
    - origin: B1A1
      destination: A1B2
      veh_per_hour: 163.7
    - origin: B1A1
      destination: A1B3
      veh_per_hour: 124.6
    - origin: B2A1
      destination: A1B1
      veh_per_hour: 129.4
    - origin: B2A1
      destination: A1B3
      veh_per_hour: 167.9
    - origin: B3A1
      destination: A1B1
      veh_per_hour: 112.2
    - origin: B3A1
      destination: A1B2
      veh_per_hour: 160.2
    begin: 0.0
    speed_limit: 11.11
  - name: '04'
    network: /work/exp20/configs/intersections/04.net.xml
    route: null
    origin: B1A1
    destination: A1B2
    additional_files: []
    route_files: []
    background:
    - origin: B1A1
      destination: A1B2
      veh_per_hour: 130.8
    - origin: B1A1
      destination: A1B3
      veh_per_hour: 116.4
    - origin: B2A1
      destination: A1B1
      veh_per_hour: 189.7
    - origin: B2A1
      destination: A1B3
      veh_per_hour: 56.1
    - origin: B3A1
      destination: A1B1
      veh_per_hour: 159.8
    - origin: B3A1
      destination: A1B2
      veh_per_hour: 142.2
    begin: 0.0
    speed_limit: 16.67
  - name: '05'
    network: /work/exp20/configs/intersections/05.net.xml
    route: null
    origin: B1A1
    destination: A1B3
    additional_files: []
    route_files: []
    background:
    - origin: B1A1
      destination: A1B2
      veh_per_hour: 137.9
    - origin: B1A1
      destination: A1B3
      veh_per_hour: 133.1
    - origin: B1A1
      destination: A1B4
      veh_per_hour: 171.5
    - origin: B2A1
      destination: A1B1
      veh_per_hour: 134.1
    - origin: B2A1
      destination: A1B3
      veh_per_hour: 93.3
    - origin: B2A1
      destination: A1B4
      veh_per_hour: 111.9
    - origin: B3A1
      destination: A1B1
      veh_per_hour: 172.7
    - origin: B3A1
      destination: A1B2
      veh_per_hour: 144.0
    - origin: B3A1
      destination: A1B4
      veh_per_hour: 193.9
    - origin: B4A1
      destination: A1B1
      veh_per_hour: 105.4
    - origin: B4A1
      destination: A1B2
      veh_per_hour: 132.9
    - origin: B4A1
      destination: A1B3
      veh_per_hour: 139.1
    begin: 0.0
    speed_limit: 8.33
  - name: '06'
    network: /work/exp20/configs/intersections/06.net.xml
    route: null
    origin: B1A1
    destination: A1B2
    additional_files: []
    route_files: []
    background:
    - origin: B1A1
      destination: A1B2
      veh_per_hour: 155.4
    - origin: B1A1
      destination: A1B3
      veh_per_hour: 191.6
    - origin: B2A1
      destination: A1B1
      veh_per_hour: 69.0
    - origin: B2A1
      destination: A1B3
      veh_per_hour: 179.7
    - origin: B3A1
      destination: A1B1
      veh_per_hour: 58.9
    - origin: B3A1
      destination: A1B2
      veh_per_hour: 107.1
    begin: 0.0
    speed_limit: 8.33
  - name: '07'
    network: /work/exp20/configs/intersections/07.net.xml
    route: null
    origin: B1A1
    destination: A1B3
    additional_files: []
    route_files: []
    background:
    - origin: B1A1
      destination: A1B2
      veh_per_hour: 179.1
    - origin: B1A1
      destination: A1B3
      veh_per_hour: 87.1
    - origin: B1A1
      destination: A1B4
      veh_per_hour: 71.2
    - origin: B2A1
      destination: A1B1
      veh_per_hour: 150.5
    - origin: B2A1
      destination: A1B3
      veh_per_hour: 157.2
    - origin: B2A1
      destination: A1B4
      veh_per_hour: 75.1
    - origin: B3A1
      destination: A1B1
      veh_per_hour: 109.3
    - origin: B3A1
      destination: A1B2
      veh_per_hour: 186.5
    - origin: B3A1
      destination: A1B4
      veh_per_hour: 134.2
    - origin: B4A1
      destination: A1B1
      veh_per_hour: 136.8
    - origin: B4A1
      destination: A1B2
      veh_per_hour: 79.1
    - origin: B4A1
      destination: A1B3
      veh_per_hour: 128.9
    begin: 0.0
    speed_limit: 13.89
  - name: 08
    network: /work/exp20/configs/intersections/08.net.xml
    route: null
    origin: B1A1
    destination: A1B3
    additional_files: []
    route_files: []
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
    begin: 0.0
    speed_limit: 11.11
  - name: 09
    network: /work/exp20/configs/intersections/09.net.xml
    route: null
    origin: B1A1
    destination: A1B3
    additional_files: []
    route_files: []
    background:
    - origin: B1A1
      destination: A1B2
      veh_per_hour: 156.6
    - origin: B1A1
      destination: A1B3
      veh_per_hour: 119.1
    - origin: B1A1
      destination: A1B4
      veh_per_hour: 126.1
    - origin: B2A1
      destination: A1B1
      veh_per_hour: 168.4
    - origin: B2A1
      destination: A1B3
      veh_per_hour: 63.9
    - origin: B2A1
      destination: A1B4
      veh_per_hour: 136.8
    - origin: B3A1
      destination: A1B1
      veh_per_hour: 79.6
    - origin: B3A1
      destination: A1B2
      veh_per_hour: 171.2
    - origin: B3A1
      destination: A1B4
      veh_per_hour: 123.3
    - origin: B4A1
      destination: A1B1
      veh_per_hour: 198.3
    - origin: B4A1
      destination: A1B2
      veh_per_hour: 77.4
    - origin: B4A1
      destination: A1B3
      veh_per_hour: 194.5
    begin: 0.0
    speed_limit: 8.33
  - name: '10'
    network: /work/exp20/configs/intersections/10.net.xml
    route: null
    origin: B1A1
    destination: A1B2
    additional_files: []
    route_files: []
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
    begin: 0.0
    speed_limit: 13.89
  - name: '11'
    network: /work/exp20/configs/intersections/11.net.xml
    route: null
    origin: B1A1
    destination: A1B2
    additional_files: []
    route_files: []
    background:
    - origin: B1A1
      destination: A1B2
      veh_per_hour: 125.6
    - origin: B1A1
      destination: A1B3
      veh_per_hour: 163.0
    - origin: B2A1
      destination: A1B1
      veh_per_hour: 187.1
    - origin: B2A1
      destination: A1B3
      veh_per_hour: 121.4
    - origin: B3A1
      destination: A1B1
      veh_per_hour: 179.6
    - origin: B3A1
      destination: A1B2
      veh_per_hour: 155.2
    begin: 0.0
    speed_limit: 8.33
  - name: '12'
    network: /work/exp20/configs/intersections/12.net.xml
    route: null
    origin: B1A1
    destination: A1B3
    additional_files: []
    route_files: []
    background:
    - origin: B1A1
      destination: A1B2
      veh_per_hour: 173.9
    - origin: B1A1
      destination: A1B3
      veh_per_hour: 129.8
    - origin: B1A1
      destination: A1B4
      veh_per_hour: 172.0
    - origin: B2A1
      destination: A1B1
      veh_per_hour: 199.6
    - origin: B2A1
      destination: A1B3
      veh_per_hour: 102.6
    - origin: B2A1
      destination: A1B4
      veh_per_hour: 75.7
    - origin: B3A1
      destination: A1B1
      veh_per_hour: 108.8
    - origin: B3A1
      destination: A1B2
      veh_per_hour: 163.0
    - origin: B3A1
      destination: A1B4
      veh_per_hour: 115.9
    - origin: B4A1
      destination: A1B1
      veh_per_hour: 138.3
    - origin: B4A1
      destination: A1B2
      veh_per_hour: 69.1
    - origin: B4A1
      destination: A1B3
      veh_per_hour: 158.9
    begin: 0.0
    speed_limit: 11.11
  - name: '13'
    network: /work/exp20/configs/intersections/13.net.xml
    route: null
    origin: B1A1
    destination: A1B2
    additional_files: []
    route_files: []
    background:
    - origin: B1A1
      destination: A1B2
      veh_per_hour: 191.6
    - origin: B1A1
      destination: A1B3
      veh_per_hour: 79.9
    - origin: B2A1
      destination: A1B1
      veh_per_hour: 126.8
    - origin: B2A1
      destination: A1B3
      veh_per_hour: 53.6
    - origin: B3A1
      destination: A1B1
      veh_per_hour: 74.5
    - origin: B3A1
      destination: A1B2
      veh_per_hour: 182.5
    begin: 0.0
    speed_limit: 16.67
  - name: '14'
    network: /work/exp20/configs/intersections/14.net.xml
    route: null
    origin: B1A1
    destination: A1B3
    additional_files: []
    route_files: []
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
    begin: 0.0
    speed_limit: 11.11
  - name: '15'
    network: /work/exp20/configs/intersections/15.net.xml
    route: null
    origin: B1A1
    destination: A1B2
    additional_files: []
    route_files: []
    background:
    - origin: B1A1
      destination: A1B2
      veh_per_hour: 56.1
    - origin: B1A1
      destination: A1B3
      veh_per_hour: 79.1
    - origin: B2A1
      destination: A1B1
      veh_per_hour: 191.8
    - origin: B2A1
      destination: A1B3
      veh_per_hour: 74.4
    - origin: B3A1
      destination: A1B1
      veh_per_hour: 177.8
    - origin: B3A1
      destination: A1B2
      veh_per_hour: 173.3
    begin: 0.0
    speed_limit: 11.11
  - name: '16'
    network: /work/exp20/configs/intersections/16.net.xml
    route: null
    origin: B1A1
    destination: A1B3
    additional_files: []
    route_files: []
    background:
    - origin: B1A1
      destination: A1B2
      veh_per_hour: 198.6
    - origin: B1A1
      destination: A1B3
      veh_per_hour: 89.7
    - origin: B1A1
      destination: A1B4
      veh_per_hour: 174.6
    - origin: B1A1
      destination: A1B5
      veh_per_hour: 76.0
    - origin: B2A1
      destination: A1B1
      veh_per_hour: 138.0
    - origin: B2A1
      destination: A1B3
      veh_per_hour: 193.8
    - origin: B2A1
      destination: A1B4
      veh_per_hour: 157.5
    - origin: B2A1
      destination: A1B5
      veh_per_hour: 197.1
    - origin: B3A1
      destination: A1B1
      veh_per_hour: 136.2
    - origin: B3A1
      destination: A1B2
      veh_per_hour: 197.5
    - origin: B3A1
      destination: A1B4
      veh_per_hour: 175.6
    - origin: B3A1
      destination: A1B5
      veh_per_hour: 166.7
    - origin: B4A1
      destination: A1B1
      veh_per_hour: 183.3
    - origin: B4A1
      destination: A1B2
      veh_per_hour: 144.7
    - origin: B4A1
      destination: A1B3
      veh_per_hour: 103.5
    - origin: B4A1
      destination: A1B5
      veh_per_hour: 129.2
    - origin: B5A1
      destination: A1B1
      veh_per_hour: 84.0
    - origin: B5A1
      destination: A1B2
      veh_per_hour: 166.6
    - origin: B5A1
      destination: A1B3
      veh_per_hour: 75.5
    - origin: B5A1
      destination: A1B4
      veh_per_hour: 136.6
    begin: 0.0
    speed_limit: 16.67
  - name: '17'
    network: /work/exp20/configs/intersections/17.net.xml
    route: null
    origin: B1A1
    destination: A1B3
    additional_files: []
    route_files: []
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
    begin: 0.0
    speed_limit: 11.11
  - name: '18'
    network: /work/exp20/configs/intersections/18.net.xml
    route: null
    origin: B1A1
    destination: A1B3
    additional_files: []
    route_files: []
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
    begin: 0.0
    speed_limit: 8.33
  - name: '19'
    network: /work/exp20/configs/intersections/19.net.xml
    route: null
    origin: B1A1
    destination: A1B3
    additional_files: []
    route_files: []
    background:
    - origin: B1A1
      destination: A1B2
      veh_per_hour: 104.1
    - origin: B1A1
      destination: A1B3
      veh_per_hour: 136.5
    - origin: B1A1
      destination: A1B4
      veh_per_hour: 129.2
    - origin: B2A1
      destination: A1B1
      veh_per_hour: 103.3
    - origin: B2A1
      destination: A1B3
      veh_per_hour: 145.6
    - origin: B2A1
      destination: A1B4
      veh_per_hour: 151.4
    - origin: B3A1
      destination: A1B1
      veh_per_hour: 133.7
    - origin: B3A1
      destination: A1B2
      veh_per_hour: 108.1
    - origin: B3A1
      destination: A1B4
      veh_per_hour: 143.6
    - origin: B4A1
      destination: A1B1
      veh_per_hour: 138.8
    - origin: B4A1
      destination: A1B2
      veh_per_hour: 101.0
    - origin: B4A1
      destination: A1B3
      veh_per_hour: 95.5
    begin: 0.0
    speed_limit: 16.67
  network_names:
  - '16'
mdp:
  reward: episodic
  weights:
    energy: 1.0
    delay: 1.0
  decision_interval: 1.0
  horizon: 600.0
  a_min: -4.5
  a_max: 3.0
  chi:
    x: 500.0
    v: 13.88
    a: 7.5
  incomplete_delay_penalty: 300.0
  energy_after_line: 0.0
  base_controller: glosa
  energy_unit: wh
ars:
  iterations: 100
  directions: 8
  top_directions: 4
  step_size: 0.05
  noise: 0.2
  reward_shift: 0.0
workers:
  count: 1
  backend: libsumo
  gui: false
  env: default
  env_kwargs: {}
  task_timeout: 300.0
  max_task_attempts: 3
  prewarmed_states: 0
baselines:
  glosa_min_speed: 4.0
seeds:
  train:
  - 1000000
  - 2147483647
  validation:
  - 100000
  - 199999
  test:
  - 200000
  - 299999
eval:
  every: 20
  episodes: 25
  seeds_from: 100000
logging:
  mcap: none
  every: 10
checkpoint:
  every: 10
  keep: 3
