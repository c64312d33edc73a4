/* ----------------------------------------------------------------------
   Tangential contact model `kinetic_coulomb` for LIGGGHTS 3.8.0 (bed-impact-dem).

   Kinetic Coulomb friction of the thesis (Gaebler 2007, eq 4.18):

     F_ct = -mu |F_n| t,   t = v_t / |v_t|

   with F_n = sidata.Fn, the net normal force of the normal model (for
   `gaebler`: F_cn + F_adh), v_t the relative tangential velocity of the
   contact point (including spin when the integrator rotates the particles).

   Regularization (documented in custom_contact/README.md): pure kinetic
   friction chatters when v_t passes zero. The force is capped so that the
   impulse of one time step can at most bring the contact's sliding velocity
   to rest and never reverse it:

     |F_ct| = min( mu |F_n|,  m_t |v_t| / dt ),   m_t = (2/7) m*

   m_t is the effective tangential mass of two rolling solid spheres (the
   smallest one the contact can have); with spin off the contact point's
   inertia is m*, so the cap is then conservative by 7/2 and still cannot
   reverse. No tangential spring: the contact stores no history.

   Deck syntax: pair_style gran model <normal> tangential kinetic_coulomb
   Property: coefficientFriction  peratomtypepair  mu [-]
------------------------------------------------------------------------- */

#ifdef TANGENTIAL_MODEL

TANGENTIAL_MODEL(TANGENTIAL_KINETIC_COULOMB,kinetic_coulomb,10)

#else

#ifndef TANGENTIAL_MODEL_KINETIC_COULOMB_H_
#define TANGENTIAL_MODEL_KINETIC_COULOMB_H_

#include "contact_models.h"
#include "tangential_model_base.h"
#include "global_properties.h"
#include "update.h"
#include <cmath>
#include <algorithm>

namespace LIGGGHTS {
namespace ContactModels {

namespace KineticCoulomb {
  // effective tangential mass of two solid spheres rolling: 1/m_t = (1 + 5/2)/m*
  static const double TANGENTIAL_MASS_FACTOR = 2.0 / 7.0;

  // |F_ct| = mu |F_n|                                                   (eq 4.18)
  inline double coulomb_limit(double mu, double Fn) { return mu * std::fabs(Fn); }

  // the largest friction that does not reverse v_t within one step (regularization)
  inline double no_reversal_limit(double meff, double vt, double dt)
  { return TANGENTIAL_MASS_FACTOR * meff * vt / dt; }
}

template<>
class TangentialModel<TANGENTIAL_KINETIC_COULOMB> : public TangentialModelBase
{
public:
  static const int MASK = CM_CONNECT_TO_PROPERTIES | CM_SURFACES_INTERSECT;

  TangentialModel(LAMMPS * lmp, IContactHistorySetup * hsetup, class ContactModelBase * cmb) :
    TangentialModelBase(lmp, hsetup, cmb), coeffFrict(NULL) {}

  inline void registerSettings(Settings &) {}
  inline void postSettings(IContactHistorySetup *, ContactModelBase *) {}

  inline void connectToProperties(PropertyRegistry & registry)
  {
    registry.registerProperty("coeffFrict", &MODEL_PARAMS::createCoeffFrict);
    registry.connect("coeffFrict", coeffFrict, "tangential_model kinetic_coulomb");
  }

  inline void surfacesIntersect(const SurfacesIntersectData & sidata, ForceData & i_forces, ForceData & j_forces)
  {
    using namespace KineticCoulomb;
    if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_TANGENTIAL_MODEL;
    const double vt = std::sqrt(sidata.vtr1*sidata.vtr1 + sidata.vtr2*sidata.vtr2 + sidata.vtr3*sidata.vtr3);
    if (vt <= 0.0) return;
    const double Ft = std::min(coulomb_limit(coeffFrict[sidata.itype][sidata.jtype], sidata.Fn),
                               no_reversal_limit(sidata.meff, vt, update->dt));
    const double scale = (sidata.is_wall ? sidata.area_ratio : 1.0) * Ft / vt;
    const double Ft1 = -scale * sidata.vtr1;
    const double Ft2 = -scale * sidata.vtr2;
    const double Ft3 = -scale * sidata.vtr3;

    // torque on i and j: -r (n x F_t), as in LIGGGHTS's stock tangential models
    const double enx = sidata.en[0], eny = sidata.en[1], enz = sidata.en[2];
    const double tor1 = eny*Ft3 - enz*Ft2;
    const double tor2 = enz*Ft1 - enx*Ft3;
    const double tor3 = enx*Ft2 - eny*Ft1;

    i_forces.delta_F[0] += Ft1;
    i_forces.delta_F[1] += Ft2;
    i_forces.delta_F[2] += Ft3;
    i_forces.delta_torque[0] += -sidata.cri * tor1;
    i_forces.delta_torque[1] += -sidata.cri * tor2;
    i_forces.delta_torque[2] += -sidata.cri * tor3;
    if (!sidata.is_wall) {
      j_forces.delta_F[0] -= Ft1;
      j_forces.delta_F[1] -= Ft2;
      j_forces.delta_F[2] -= Ft3;
      j_forces.delta_torque[0] += -sidata.crj * tor1;
      j_forces.delta_torque[1] += -sidata.crj * tor2;
      j_forces.delta_torque[2] += -sidata.crj * tor3;
    }
  }

  inline void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
  inline void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
  inline void surfacesClose(SurfacesCloseData & scdata, ForceData &, ForceData &)
  {
    if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_TANGENTIAL_MODEL;
  }

private:
  double ** coeffFrict;
};

} // namespace ContactModels
} // namespace LIGGGHTS

#endif // TANGENTIAL_MODEL_KINETIC_COULOMB_H_
#endif
