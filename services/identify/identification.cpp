#include "identification.hpp"

#include <cmath>

#include "prbs.hpp"

namespace auv::identify {

Identification run_identification(const MissionConfig& mission, const ExperimentSpec& spec, double amplitude_deg,
                                  Structure structure, const std::string& produced_by) {
  const double T = mission.sample_period_s;
  Identification id;
  id.spec = spec;
  id.amplitude_deg = amplitude_deg;
  id.structure = structure;
  id.experiment = run_experiment(mission, spec);
  const std::vector<double> fresh = prbs(spec.samples, spec.amplitude_rad, spec.min_hold_samples, spec.seed + 1);
  id.validation = record_open_loop(mission, fresh, mission.plant.noise.seed + 1);
  id.fit = fit_yaw_model(id.experiment.record, structure);
  id.nomoto = nomoto_yaw_model(mission.vehicle);
  id.nomoto_d = mpc::discretise_zoh(id.nomoto, T);
  id.model = id.fit.model;
  id.model.speed_mps = mission.vehicle.speed_mps;
  id.model.produced_by = produced_by;

  id.step_n = static_cast<std::size_t>(std::ceil(120.0 / T)) + 1;
  const double one_deg = deg2rad(1.0);
  id.step_plant = plant_step_response_r(mission, one_deg, id.step_n);
  id.step_fit = step_response_r(id.fit.discrete, one_deg, id.step_n);
  id.step_nomoto = step_response_r(id.nomoto_d, one_deg, id.step_n);
  id.hp = mission.mpc.prediction_horizon;
  id.one_fit = prediction_error(id.fit.discrete, id.validation.record, 1);
  id.one_nomoto = prediction_error(id.nomoto_d, id.validation.record, 1);
  id.hp_fit = prediction_error(id.fit.discrete, id.validation.record, id.hp);
  id.hp_nomoto = prediction_error(id.nomoto_d, id.validation.record, id.hp);
  return id;
}

}  // namespace auv::identify
