name: ant
seed: 0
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
mdp:
  reward: episodic
  weights:
    energy: 6.0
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
  base_controller: none
  energy_unit: wh
ars:
  iterations: 400
  directions: 60
  top_directions: 20
  step_size: 0.015
  noise: 0.025
  reward_shift: 1.0
workers:
  count: 2
  backend: libsumo
  gui: false
  env: gymnasium:Ant-v5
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
  every: 10
  episodes: 10
  seeds_from: 100000
  stop_at: 3580.0
logging:
  mcap: none
  every: 10
checkpoint:
  every: 10
  keep: 2
