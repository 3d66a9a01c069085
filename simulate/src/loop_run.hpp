#pragma once
// One run of a closed loop: plant, SI, sensor, channel and controller over t = 1..T, drawing
// from the run's own random streams.

#include <cstdint>

#include "loop_model.hpp"
#include "sdr_schedule.hpp"

namespace modjscc::simulate {

// Fills costs[0..T-1] with the run's Jbar_t (t = 1..T) and returns its mean channel power.
// Throws outside_supported_range, naming the run and step, where the controller lost track.
double simulate_run(const LoopModel& model, const SdrSchedule& schedule, std::uint64_t run,
                    double* costs);

}  // namespace modjscc::simulate
