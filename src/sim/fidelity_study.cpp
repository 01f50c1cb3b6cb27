#include "fracopt/sim/fidelity_study.hpp"

namespace fracopt::sim {

std::vector<FidelityVariant> fidelity_variants(const design::Design& design) {
  using design::FidelityPreset;
  const Fidelity ref = make_fidelity(design, FidelityPreset::kReference);
  const Fidelity standard = make_fidelity(design, FidelityPreset::kStandard);
  const Fidelity screening = make_fidelity(design, FidelityPreset::kScreening);
  std::vector<FidelityVariant> v;
  v.push_back({"reference", "the baseline: 0.3 T_R, 20 steps per contact, fine fluid step", ref});
  v.push_back({"standard", "the standard preset", standard});
  v.push_back({"screening", "the screening preset", screening});

  Fidelity f = ref;
  f.rayleigh_fraction = standard.rayleigh_fraction;
  f.steps_per_contact = standard.steps_per_contact;
  v.push_back({"reference+standard_dem_step", "DEM step of standard", f});

  if (standard.cfd_dt_s != ref.cfd_dt_s) {
    f = ref;
    f.cfd_dt_s = standard.cfd_dt_s;
    v.push_back({"reference+standard_cfd_step", "fluid step of standard", f});
  }
  if (screening.cfd_dt_s != ref.cfd_dt_s && screening.cfd_dt_s != standard.cfd_dt_s) {
    f = ref;
    f.cfd_dt_s = screening.cfd_dt_s;
    v.push_back({"reference+screening_cfd_step", "fluid step of screening", f});
  }
  f = ref;
  f.stiffness_scale = screening.stiffness_scale;
  v.push_back({"reference+soft_contacts",
               "contact stiffness of screening, adhesion rescaled to keep the pull-off force", f});
  if (ref.fluid_model == design::FluidModel::kDepthAveraged) {
    f = ref;
    f.fluid_model = design::FluidModel::k3d;
    v.push_back({"reference+3d_fluid", "the paper's 3-D fluid grid instead of depth-averaged", f});
  }
  return v;
}

}  // namespace fracopt::sim
