frontend:
  window: 80
  flight_band: [0.5, 3.0]
  allocation: {max_speed: 10, max_acceleration: 5}
sensor:
  lidar: mid360
trial:
  time_limit: 30
