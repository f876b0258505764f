/* euroc_table.h — EuRoC V1_01's IMU stream and synthesized position fixes as arrays compiled into a
 * firmware image (the board has no file system). firmware/euroc_table_writer.cpp writes the .cpp that
 * defines them, at build time, from ../shared/data; euroc_window.cpp reads them on the board and on
 * the host alike. Values are float (what the board integrates), stamps int64 nanoseconds. */
#pragma once

#include <cstdint>

namespace wolfpack_fw {

struct EurocImuRow {
  std::int64_t t_ns;
  float u[6];  // accelerometer [m/s²], gyroscope [rad/s], IMU frame = body frame
};

struct EurocFixRow {
  std::int64_t t_ns;
  float z[3];      // the antenna's position fix [m] (truth + lever arm + noise)
  float p_true[3];  // the ground-truth IMU position at t [m]
  float q_true[4];  // the ground-truth orientation at t (x, y, z, w)
};

struct EurocHeader {
  float p0[3], v0[3], q0[4];  // ground truth at the first IMU sample
  float acc_noise, gyro_noise, acc_drift, gyro_drift;  // sensor.yaml's densities
  float lever[3], sigma;      // of the synthesized fixes
  std::uint32_t imu_count, fix_count;
};

extern const EurocHeader kEurocHeader;
extern const EurocImuRow kEurocImu[];
extern const EurocFixRow kEurocFixes[];

}  // namespace wolfpack_fw
