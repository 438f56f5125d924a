#include "quality_report.h"

#include <chrono>

namespace graspkit::app {

json quality_json(const grasp::ContactSet& set, grasp::WrenchSpaceEvaluator& evaluator) {
  using Clock = std::chrono::steady_clock;
  const auto microseconds = [](Clock::time_point from) {
    return std::chrono::duration<double, std::micro>(Clock::now() - from).count();
  };
  auto start = Clock::now();
  const grasp::GraspQuality q = evaluator.evaluate(set.contacts, set.options, false);
  const double us = microseconds(start);
  start = Clock::now();
  const double volume = evaluator.evaluate(set.contacts, set.options, true).volume;
  const double volume_us = microseconds(start);
  return {{"status", grasp::to_string(q.status)},
          {"force_closure", q.force_closure},
          {"epsilon", q.epsilon},
          {"volume", volume},
          {"time_us", us},
          {"volume_time_us", volume_us}};
}

}  // namespace graspkit::app
