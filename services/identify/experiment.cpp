#include "experiment.hpp"

#include "auv/common/lateral_model.hpp"
#include "plant_core.hpp"
#include "prbs.hpp"

namespace auv::identify {

PlantRecord record_open_loop(const MissionConfig& mission, const std::vector<double>& u, std::uint64_t noise_seed) {
  plant::VehicleSimulator sim(mission.vehicle, mission.plant);
  NoiseParams noise_params = mission.plant.noise;
  noise_params.seed = noise_seed;
  plant::MeasurementNoise noise(noise_params);
  PlantRecord out;
  out.record.period_s = mission.sample_period_s;
  out.record.psi.reserve(u.size());
  out.record.r.reserve(u.size());
  out.record.u.reserve(u.size());
  for (double cmd : u) {
    const plant::Measurement m = noise.measure(sim.truth());
    out.record.psi.push_back(m.psi);
    out.record.r.push_back(m.r);
    out.record.u.push_back(cmd);
    const plant::StepReport rep = sim.step(cmd, mission.sample_period_s);
    out.rate_limited += rep.rate_limited ? 1 : 0;
    out.saturated += rep.saturated ? 1 : 0;
  }
  return out;
}

PlantRecord run_experiment(const MissionConfig& mission, const ExperimentSpec& spec) {
  return record_open_loop(mission, prbs(spec.samples, spec.amplitude_rad, spec.min_hold_samples, spec.seed),
                          mission.plant.noise.seed);
}

std::vector<double> plant_step_response_r(const MissionConfig& mission, double u, std::size_t samples) {
  plant::VehicleSimulator sim(mission.vehicle, mission.plant);
  std::vector<double> r(samples);
  for (std::size_t k = 0; k < samples; ++k) {
    r[k] = sim.truth().lateral(plant::kR);
    sim.step(u, mission.sample_period_s);
  }
  return r;
}

YawModelParams nomoto_yaw_model(const VehicleParams& vehicle) {
  const plant::NomotoModel n = plant::nomoto_from_sway_yaw(vehicle, vehicle.speed_mps);
  YawModelParams m;
  m.a = 0;
  m.b = 1;
  m.c = 0;
  m.d = -1.0 / n.T;
  m.e = 0;
  m.f = n.K / n.T;
  m.speed_mps = vehicle.speed_mps;
  m.produced_by = "nomoto_from_sway_yaw";
  return m;
}

}  // namespace auv::identify
