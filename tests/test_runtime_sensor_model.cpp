// A sensor is one class behind its interface (runtime/simulation/sensor_model.hpp): a test's own
// rate sensor and attitude sensor, defined here and nowhere else, reach a run flown by fly() through
// FlyOptions, and give the run the library's GyroSensor and AttitudeSensor give for the same errors.
#define BOOST_TEST_MODULE runtime_sensor_model
#include <boost/test/unit_test.hpp>

#include "etalon/runtime/flight/program_motion.hpp"
#include "etalon/runtime/scenario/fly.hpp"
#include "etalon/runtime/simulation/attitude_sensor.hpp"
#include "etalon/runtime/simulation/gyro_sensor.hpp"
#include "etalon/runtime/simulation/sensor_model.hpp"

#include <cmath>
#include <memory>

namespace etalon {
namespace {

// A gyro with a constant bias and nothing else: ω_X + b.
class BiasedRate : public RateSensorModel {
 public:
  explicit BiasedRate(const Eigen::Vector3d& b) : b_(b) {}
  Eigen::Vector3d read(double, const Eigen::Vector3d& omega_x) override {
    ++readings;
    return omega_x + b_;
  }
  int readings = 0;

 private:
  Eigen::Vector3d b_;
};

// An attitude sensor that reads the truth exactly.
class ExactAttitude : public AttitudeSensorModel {
 public:
  Eigen::Quaterniond measure(double, const Eigen::Quaterniond& truth) override {
    ++fixes;
    return truth;
  }
  int fixes = 0;
};

RunSpec sampled_slew() {
  Eigen::Matrix3d J;
  J << 12, -1.5, 0.8, -1.5, 9, -0.6, 0.8, -0.6, 7;
  RunSpec run(LoopSetup{Law::find("(5.7)-(5.12)"), ScalarGains(1.0, 0.25), InertiaTensor(J)});
  run.program = std::make_shared<RestProgram>(Eigen::Quaterniond::Identity());
  run.torque = [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) { return Eigen::Vector3d::Zero().eval(); };
  run.initial = BodyState{Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 2, -1).normalized())),
                          Eigen::Vector3d(0.01, -0.02, 0.015)};
  run.duration = 20;
  run.rate_hz = 50;
  run.output_interval = 1;
  return run;
}

BOOST_AUTO_TEST_CASE(a_rate_sensor_class_reaches_the_run_as_the_gyro_does) {
  RunSpec run = sampled_slew();
  const Eigen::Vector3d bias(2e-3, -1e-3, 5e-4);
  auto own = std::make_shared<BiasedRate>(bias);
  FlyOptions with_own;
  with_own.gyro = read_by(own);
  const FlownRun a = fly(run, with_own);
  run.gyro.bias = bias;  // the library's gyro, bias only: the same readings
  const FlownRun b = fly(run);
  BOOST_TEST(own->readings == 1000 + 1);  // every control step of 20 s at 50 Hz, and the start
  BOOST_TEST(a.completed());
  BOOST_TEST(a.final_error_deg == b.final_error_deg);
  BOOST_TEST(a.max_mu_error == b.max_mu_error);
  BOOST_TEST(a.samples.size() == b.samples.size());
  // The bias is felt: the run is not the exact-rate one.
  run.gyro = GyroErrors{};
  const FlownRun exact = fly(run);
  BOOST_TEST(std::abs(a.max_mu_error - exact.max_mu_error) > 1e-6);
}

BOOST_AUTO_TEST_CASE(an_attitude_sensor_class_reaches_the_fixes) {
  RunSpec run = sampled_slew();
  run.fix_every = 10;  // a fix every 10 control steps: 5 Hz
  run.fix_noise_rad = 0;
  auto own = std::make_shared<ExactAttitude>();
  FlyOptions with_own;
  with_own.attitude = measured_by(own);
  const FlownRun a = fly(run, with_own);
  const FlownRun b = fly(run);  // the library's AttitudeSensor at zero noise: the truth, exactly
  BOOST_TEST(own->fixes >= 99);
  BOOST_TEST(own->fixes <= 101);
  BOOST_TEST(a.final_error_deg == b.final_error_deg);
  BOOST_TEST(a.max_mu_error == b.max_mu_error);
}

}  // namespace
}  // namespace etalon
