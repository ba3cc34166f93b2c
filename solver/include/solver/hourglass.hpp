#pragma once
// Hourglass control as *HOURGLASS and *CONTROL_HOURGLASS give it, for shells and solids alike.
// LS-DYNA's types fall into two forms: IHQ 1-3 viscous (forces proportional to the hourglass
// velocities, energy dissipated), IHQ 4-5 stiffness (hourglass resultants accumulated from the
// hourglass rates, energy stored). Each element family says how QM scales its own resistance.

namespace solver {

enum class HourglassForm { viscous, stiffness };

struct Hourglass {
  HourglassForm form = HourglassForm::viscous;  ///< LS-DYNA's default, IHQ = 1
  double qm = 0.1;                              ///< QM, dimensionless
};

}  // namespace solver
