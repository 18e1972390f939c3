// The sensor section and the --sensor spec: what they accept and the one line they reject with.
#include "forage/io/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <string>

namespace forage::io {
namespace {

std::string with_sensor(const std::string& sensor) {
  return "name: a\nbounds: [0, 0, 10, 10]\ngoal: [9, 9]\nrobots:\n  - {name: r, start: [1, 1]}\nsensor: " + sensor + "\n";
}

std::string error_of(const std::string& sensor) {
  try {
    parse_scenario(with_sensor(sensor), "f.yaml");
    return "accepted";
  } catch (const ScenarioError& e) {
    return e.what();
  }
}

TEST(SensorLoader, ReadsALidar) {
  const Scenario s = parse_scenario(
      with_sensor("{model: lidar, fov: 4.71, rays: 360, range: 8, range_min: 0.1, noise: 0.01, dropout: 0.1}"), "f.yaml");
  EXPECT_EQ(s.sensor.model, SensorModel::Lidar);
  EXPECT_EQ(s.sensor.fov, 4.71);
  EXPECT_EQ(s.sensor.rays, 360);
  EXPECT_EQ(s.sensor.range, 8.0);
  EXPECT_EQ(s.sensor.range_min, 0.1);
  EXPECT_EQ(s.sensor.noise, 0.01);
  EXPECT_EQ(s.sensor.dropout, 0.1);
  EXPECT_EQ(sensor_spec(s.sensor), "lidar[fov=4.71,rays=360,range_min=0.1,noise=0.01,dropout=0.1]");
}

TEST(SensorLoader, OmniIsTheDefault) {
  EXPECT_EQ(parse_scenario(with_sensor("{range: 12}"), "f.yaml").sensor.model, SensorModel::Omni);
  EXPECT_EQ(sensor_spec(SensorParams{}), "omni");
}

TEST(SensorLoader, RejectsBadFieldsInOneLine) {
  EXPECT_EQ(error_of("{model: sonar}"), "f.yaml:6:17: sensor.model: must be omni or lidar, got 'sonar'");
  EXPECT_EQ(error_of("{fov: 2}"), "f.yaml:6:15: sensor.fov: only for model: lidar");
  EXPECT_EQ(error_of("{model: lidar, rays: 0}"), "f.yaml:6:30: sensor.rays: must be a whole number in [1, 16384], got 0");
  EXPECT_EQ(error_of("{model: lidar, rays: 7.5}"),
            "f.yaml:6:30: sensor.rays: must be a whole number in [1, 16384], got 7.5");
  EXPECT_EQ(error_of("{model: lidar, rays: 1e9}"),
            "f.yaml:6:30: sensor.rays: must be a whole number in [1, 16384], got 1e+09");
  EXPECT_EQ(error_of("{model: lidar, fov: 7}"), "f.yaml:6:29: sensor.fov: must be in (0, 2 pi] radians, got 7");
  EXPECT_EQ(error_of("{model: lidar, fov: 0}"), "f.yaml:6:29: sensor.fov: must be in (0, 2 pi] radians, got 0");
  EXPECT_EQ(error_of("{model: lidar, dropout: 1}"), "f.yaml:6:33: sensor.dropout: must be in [0, 0.9], got 1");
  EXPECT_EQ(error_of("{model: lidar, noise: -1}"), "f.yaml:6:31: sensor.noise: must be >= 0, got -1");
  EXPECT_EQ(error_of("{model: lidar, range: 5, range_min: 5}"),
            "f.yaml:6:45: sensor.range_min: must be < sensor.range (5), got 5");
}

TEST(SensorSpec, ParsesTheCommandLineForm) {
  SensorParams base;
  base.range = 5.0;
  const SensorParams s = parse_sensor_spec("lidar[fov=4.71,rays=720,noise=0.01]", base);
  EXPECT_EQ(s.model, SensorModel::Lidar);
  EXPECT_EQ(s.fov, 4.71);
  EXPECT_EQ(s.rays, 720);
  EXPECT_EQ(s.noise, 0.01);
  EXPECT_EQ(s.range, 5.0);  // kept from the scenario
  EXPECT_EQ(parse_sensor_spec("omni", s).model, SensorModel::Omni);
  EXPECT_EQ(parse_sensor_spec(sensor_spec(s), base).rays, 720);
}

TEST(SensorSpec, RejectsWhatItCannotRead) {
  auto error = [](const char* spec) {
    try {
      parse_sensor_spec(spec, {});
      return std::string("accepted");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
  };
  EXPECT_NE(error("radar").find("must be omni or lidar"), std::string::npos);
  EXPECT_NE(error("lidar[fov=1").find("must end with ']'"), std::string::npos);
  EXPECT_NE(error("lidar[fov]").find("must be KEY=VALUE"), std::string::npos);
  EXPECT_NE(error("lidar[fov=x]").find("must be a finite number"), std::string::npos);
  EXPECT_NE(error("lidar[beams=3]").find("unknown sensor key"), std::string::npos);
  EXPECT_NE(error("omni[fov=1]").find("only for lidar"), std::string::npos);
}

}  // namespace
}  // namespace forage::io
