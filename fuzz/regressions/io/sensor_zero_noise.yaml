rate_hz: 200
T_BS:
  data: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
gyroscope_noise_density: 0
gyroscope_random_walk: 1e-5
accelerometer_noise_density: 1e-3
accelerometer_random_walk: 1e-3
