#include "sim_host/mujoco/sim_plant.hpp"

#include <stdexcept>

#if TWIP_HAVE_MUJOCO
#include "sim_host/mujoco/mujoco_plant.hpp"
#endif

namespace twip::sim {

namespace {

class PlanarPlant final : public SimPlant {
 public:
  PlanarPlant(const PlantConfig& c, double x0, const PlantState& s) : plant_(c, x0, s) {}
  void step(const std::array<double, 2>& tau) override { plant_.step(tau); }
  const PlantState& state() const override { return plant_.state(); }
  const PlantKinematics& kinematics() const override { return plant_.kinematics(); }
  double time_s() const override { return plant_.time_s(); }
  const std::array<double, 2>& applied_torque_nm() const override { return plant_.applied_torque_nm(); }
  double energy_j() const override { return plant_.energy_j(); }
  std::vector<ContactEvent> events() const override { return plant_.events(); }

 private:
  TwipPlant plant_;
};

}  // namespace

bool mujoco_available() { return TWIP_HAVE_MUJOCO != 0; }

std::unique_ptr<SimPlant> make_sim_plant(const PlantConfig& config, double initial_contact_x_m,
                                         const PlantState& initial) {
  if (config.model != DynamicsModel::kMujoco)
    return std::make_unique<PlanarPlant>(config, initial_contact_x_m, initial);
#if TWIP_HAVE_MUJOCO
  return std::make_unique<MujocoPlant>(config, initial_contact_x_m, initial);
#else
  throw std::invalid_argument(
      "plant model \"mujoco\" is not in this build (libmujoco-dev was not found when it was configured)");
#endif
}

}  // namespace twip::sim
