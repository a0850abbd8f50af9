#include "hoikit/geometry/ceres_logging.h"

#include <ceres/ceres.h>
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <memory>
#include <sstream>

namespace hoikit {
namespace {

// r = x - 10, undefined (evaluation fails) beyond x = 2: the first full step from
// x = 0 fails, which Ceres reports with a glog warning ("Step failed to evaluate").
struct FailingBeyondTwo : ceres::SizedCostFunction<1, 1> {
  bool Evaluate(double const* const* x, double* r, double** jacobians) const override {
    if (x[0][0] > 2.0) return false;
    r[0] = x[0][0] - 10.0;
    if (jacobians != nullptr && jacobians[0] != nullptr) jacobians[0][0] = 1.0;
    return true;
  }
};

TEST(RouteCeresLogging, CeresWarningsGoToHoikitsLoggerNotStderr) {
  RouteCeresLogging("hoikit_geometry_test");
  std::ostringstream logged;
  auto logger = std::make_shared<spdlog::logger>(
      "test", std::make_shared<spdlog::sinks::ostream_sink_mt>(logged));
  logger->set_level(spdlog::level::debug);
  const auto previous = spdlog::default_logger();
  spdlog::set_default_logger(logger);

  double x = 0.0;
  ceres::Problem problem;
  problem.AddResidualBlock(new FailingBeyondTwo, nullptr, &x);
  ceres::Solver::Options options;
  options.max_num_iterations = 5;
  ceres::Solver::Summary summary;
  ::testing::internal::CaptureStderr();
  ceres::Solve(options, &problem, &summary);
  const std::string err = ::testing::internal::GetCapturedStderr();
  spdlog::set_default_logger(previous);

  EXPECT_EQ(err, "");
  EXPECT_NE(logged.str().find("ceres (trust_region_minimizer.cc:"), std::string::npos)
      << logged.str();
  EXPECT_NE(logged.str().find("Step failed to evaluate"), std::string::npos)
      << logged.str();
}

}  // namespace
}  // namespace hoikit
