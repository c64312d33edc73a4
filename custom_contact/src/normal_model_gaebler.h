/* ----------------------------------------------------------------------
   Normal contact model `gaebler` for LIGGGHTS 3.8.0 (bed-impact-dem).

   The elastic-plastic-adhesive contact of J. Gaebler, "Bed dynamics due to
   a particle impact", MSc thesis, TU Eindhoven 2007, section 4.1.1
   (eqs 4.8-4.19), with the project's decisions where the thesis is silent (docs/decisions.md):

     loading, delta <= delta_el   F = k delta^(3/2)                    (4.9)
     loading, delta >  delta_el   F = F_el + pi y R* (delta - delta_el) (4.13)
     unloading / reloading        F = (4/3) E* sqrt(R_c) (delta - delta_p)^(3/2)
                                  with R_c, delta_p fixed at the end of the
                                  approach (4.15, 4.16); elastic curve if the
                                  contact never yielded
     adhesion while overlapping   F_adh = -(3/2) pi R_c Gamma          (4.17, 4.19)

   sidata.Fn carries the net normal force F_cn + F_adh, on which a tangential
   model (e.g. `kinetic_coulomb`) bases its Coulomb limit (eq 4.18); with the
   property repulsiveFriction = 1 it carries F_cn alone (not the thesis). sidata.kt
   carries Mindlin's tangential stiffness 8 G* a at the contact radius of the
   current Hertz curve, a = sqrt(R_c (delta - delta_p)), for LIGGGHTS's stock
   `tangential history` (Coulomb friction with sticking: not in the thesis).

   Deck syntax:   pair_style gran model gaebler tangential kinetic_coulomb
                  fix ... wall/gran model gaebler tangential kinetic_coulomb ...
   Properties (fix property/global):
     youngsModulus       peratomtype  E      [Pa]
     poissonsRatio       peratomtype  nu     [-]
     yieldStress         peratomtype  sigma_y [Pa]; pair: the lower of the two
     surfaceFreeEnergy   peratomtype  gamma  [J/m^2]; pair: Gamma = 2 sqrt(gamma_i gamma_j)
     repulsiveFriction   scalar       0: the Coulomb limit on F_cn + F_adh (eq 4.18), 1: on F_cn
   History (one slot per quantity): gaebler_delta_max, gaebler_delta_p,
   gaebler_R_c (R_c = 0 while the contact has not yielded), gaebler_offset
   (0 but for a sintered neck, below). The history is
   per collision: it is cleared on the first step the surfaces are apart
   (delta <= 0), for particle pairs (patch 0004, surfacesClose) as for walls
   (fix wall/gran), so a new contact starts on the virgin curve and the
   result does not depend on when the neighbour list is rebuilt.

   Sintered necks (not in the thesis; its section 3.1.4, X/D = 0.24): a neck is a contact
   that starts yielded with the neck's contact radius a_n = (X/D) 2 R* (X/2 for equal
   spheres). It forms, on its first step with the overlap delta_0 at which it is found,
   between two particles whose per-atom property neckRatio (fix property/atom, scalar,
   optional: absent = no necks) is > 0, with the smaller ratio as X/D: its history is that
   of a virgin contact loaded to delta_max' = a_n^2/R* (R_c', delta_p' by eqs 4.15-4.16),
   shifted by offset = delta_p' + delta_r' - delta_0 so that the law sees
   delta + offset and the neck is at rest where it forms (delta_r' = (F_adh'/k(R_c'))^(2/3),
   F_cn = F_adh'). The bed keeps its geometry (the real sintering's shrinkage is not
   modelled). The neck breaks, and the contact goes on as a virgin one, when the law's
   overlap falls to delta_p': at the tension F_adh' = 1.5 pi R_c' Gamma. A deck that sets
   neckRatio for one step and then clears it sinters the contacts of that moment only.
   Necks form between particles only, not with walls.

   Written in the manner of LAMMPS's GRANULAR sub-models: one small pure
   function per equation; per-type-pair constants resolved once.
------------------------------------------------------------------------- */

#ifdef NORMAL_MODEL

NORMAL_MODEL(GAEBLER,gaebler,20)

#else

#ifndef NORMAL_MODEL_GAEBLER_H_
#define NORMAL_MODEL_GAEBLER_H_

#include "contact_models.h"
#include "normal_model_base.h"
#include "global_properties.h"
#include "fix_property_global.h"
#include "fix_property_atom.h"
#include "modify.h"
#include "error.h"
#include <cmath>

namespace LIGGGHTS {
namespace ContactModels {

namespace Gaebler {

  // y = 1.59 sigma_y: the limiting contact pressure at first yield (thesis 4.1.1,
  // after Thornton & Ning 1998)
  static const double YIELD_PRESSURE_FACTOR = 1.59;
  // F_adh = ADHESION_FACTOR * pi * R_c * Gamma (eq 4.17)
  static const double ADHESION_FACTOR = 1.5;
  // a stretched sintered neck acts until the surfaces are NECK_REACH (R_i + R_j) apart; a neck
  // that would break farther out is refused where it forms
  static const double NECK_REACH = 1.0e-3;

  // k = (4/3) E* sqrt(R)                                              (eq 4.12)
  inline double hertz_stiffness(double Estar, double R)
  { return 4.0/3.0 * Estar * std::sqrt(R); }

  // delta_el = (pi y / (2 E*))^2 R*; elastic_limit_coeff = (pi y/(2E*))^2 (eq 4.8)
  inline double elastic_limit_overlap(double elastic_limit_coeff, double Rstar)
  { return elastic_limit_coeff * Rstar; }

  // F = k delta^(3/2)                                                  (eq 4.9, 4.14)
  inline double hertz_force(double k, double delta)
  { return k * delta * std::sqrt(delta); }

  // F = F_el + pi y R* (delta - delta_el)                             (eq 4.13)
  inline double plastic_loading_force(double F_el, double y, double Rstar,
                                      double delta, double delta_el)
  { return F_el + M_PI * y * Rstar * (delta - delta_el); }

  // R_c = 4 E* a^3 / (3 F_max),  a = sqrt(R* delta_max)               (eq 4.16)
  inline double unloading_radius(double Estar, double Rstar, double delta_max, double F_max)
  {
    const double a = std::sqrt(Rstar * delta_max);
    return 4.0 * Estar * a * a * a / (3.0 * F_max);
  }

  // F_max = (4/3) E* sqrt(R_c) (delta_max - delta_p)^(3/2) solved for delta_p (eq 4.15)
  inline double plastic_overlap(double Estar, double R_c, double delta_max, double F_max)
  { return delta_max - std::cbrt(std::pow(F_max / hertz_stiffness(Estar, R_c), 2)); }

  // F = (4/3) E* sqrt(R_c) (delta - delta_p)^(3/2) for delta > delta_p, else 0 (eq 4.15)
  inline double unloading_force(double Estar, double R_c, double delta, double delta_p)
  { return delta > delta_p ? hertz_force(hertz_stiffness(Estar, R_c), delta - delta_p) : 0.0; }

  // F_adh = (3/2) pi R_c Gamma, attractive while overlapping         (eq 4.17, 4.19)
  inline double adhesion_force(double R_c, double Gamma)
  { return ADHESION_FACTOR * M_PI * R_c * Gamma; }

  // k_t = 8 G* a, a = sqrt(R_c (delta - delta_p)): Mindlin's tangential stiffness at the contact
  // radius of the Hertz curve the force lies on (R_c = R*, delta_p = 0 while elastic); only
  // LIGGGHTS's `tangential history` (Coulomb friction with sticking) uses it, not eq 4.18
  inline double tangential_stiffness(double Gstar, double R_c, double delta, double delta_p)
  { return delta > delta_p ? 8.0 * Gstar * std::sqrt(R_c * (delta - delta_p)) : 0.0; }

} // namespace Gaebler

template<>
class NormalModel<GAEBLER> : public NormalModelBase
{
public:
  NormalModel(LAMMPS * lmp, IContactHistorySetup * hsetup, class ContactModelBase *) :
    NormalModelBase(lmp, hsetup, 0),
    Yeff(NULL), Geff(NULL), yieldPressure(NULL), elasticLimitCoeff(NULL), workOfAdhesion(NULL),
    repulsiveFriction(0.0), neckRatio(NULL)
  {
    // "0": a scalar of the contact, the same seen from i or from j
    delta_max_offset = hsetup->add_history_value("gaebler_delta_max", "0");
    delta_p_offset   = hsetup->add_history_value("gaebler_delta_p", "0");
    R_c_offset       = hsetup->add_history_value("gaebler_R_c", "0");
    offset_offset    = hsetup->add_history_value("gaebler_offset", "0");
  }

  void registerSettings(Settings &) {}
  void postSettings(IContactHistorySetup *, ContactModelBase *) {}

  void connectToProperties(PropertyRegistry & registry)
  {
    registry.registerProperty("Yeff", &MODEL_PARAMS::createYeff, "model gaebler");
    registry.registerProperty("Geff", &MODEL_PARAMS::createGeff, "model gaebler");
    registry.registerProperty("gaeblerYieldPressure", &createYieldPressure, "model gaebler");
    registry.registerProperty("gaeblerWorkOfAdhesion", &createWorkOfAdhesion, "model gaebler");
    registry.connect("Yeff", Yeff, "model gaebler");
    registry.connect("Geff", Geff, "model gaebler");
    registry.connect("gaeblerYieldPressure", yieldPressure, "model gaebler");
    registry.connect("gaeblerWorkOfAdhesion", workOfAdhesion, "model gaebler");
    // repulsiveFriction (property/global scalar) 1: sidata.Fn, the load of the Coulomb limit, is the
    // repulsive force F_cn alone instead of the net F_cn + F_adh of eq 4.18, so that an adhesive
    // contact at rest (F_cn = F_adh) keeps a friction limit mu F_cn, as in the JKR-based DEM of
    // adhesive powders (Thornton & Yin 1991); 0: the thesis
    registry.registerProperty("gaeblerRepulsiveFriction", &createRepulsiveFriction, "model gaebler");
    registry.connect("gaeblerRepulsiveFriction", repulsiveFriction, "model gaebler");

    // per-atom X/D of sintered necks (optional; looked up at every init, as the deck may
    // define it after the pair style)
    neckRatio = static_cast<FixPropertyAtom*>(modify->find_fix_property("neckRatio", "property/atom", "scalar", 0, 0, "model gaebler", false));
    if (neckRatio) neighbor->register_contact_dist_factor(1.0 + Gaebler::NECK_REACH);

    const int n = registry.max_type();
    memory->destroy(elasticLimitCoeff);
    memory->create(elasticLimitCoeff, n+1, n+1, "gaebler:elasticLimitCoeff");
    for (int i = 1; i <= n; i++)
      for (int j = 1; j <= n; j++) {
        const double r = M_PI * yieldPressure[i][j] / (2.0 * Yeff[i][j]);
        elasticLimitCoeff[i][j] = r * r;
      }
  }

  ~NormalModel() { memory->destroy(elasticLimitCoeff); }

  inline double stressStrainExponent() { return 1.5; }

  inline void surfacesIntersect(SurfacesIntersectData & sidata, ForceData & i_forces, ForceData & j_forces)
  {
    using namespace Gaebler;
    if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_NORMAL_MODEL;
    const int it = sidata.itype, jt = sidata.jtype;
    const double Rstar = sidata.is_wall ? sidata.radi : sidata.radi*sidata.radj/(sidata.radi+sidata.radj);
    const double Estar = Yeff[it][jt];
    double * const hist = sidata.contact_history;
    const bool update_history = sidata.computeflag && sidata.shearupdate;
    const double delta_el = elastic_limit_overlap(elasticLimitCoeff[it][jt], Rstar);

    if (neckRatio && !sidata.is_wall && update_history && hist[offset_offset] == 0.0) {
      const double ri = neckRatio->vector_atom[sidata.i], rj = neckRatio->vector_atom[sidata.j];
      if (ri > 0.0 && rj > 0.0)
        form_neck(Estar, yieldPressure[it][jt], Rstar, delta_el, workOfAdhesion[it][jt],
                  std::min(ri, rj), sidata.deltan, sidata.radsum, hist);
    }
    double delta_max = hist[delta_max_offset], delta_p = hist[delta_p_offset];
    double R_c = hist[R_c_offset] > 0.0 ? hist[R_c_offset] : Rstar;
    // the law's overlap: the geometric one, shifted for a neck
    double delta = sidata.deltan + hist[offset_offset];
    if (hist[offset_offset] != 0.0 && delta <= delta_p) {
      // the neck has unloaded to its plastic overlap, at the tension F_adh': it breaks, and
      // the pair goes on as a virgin contact at its geometric overlap
      delta = sidata.deltan;
      delta_max = delta_p = 0.0;
      R_c = Rstar;
      if (update_history) clear_history(hist);
    }

    // R_c and delta_p of the curve this step's force lies on. A step that loads beyond
    // delta_max moves them (eq 4.15-4.16 at the new delta_max) whether or not it may write
    // the history (set-up and compute pair/gran/local calls may not), so every call sees
    // the same force and adhesion for the same state.
    double F_cn;
    if (delta >= delta_max) {
      F_cn = loading_force(Estar, yieldPressure[it][jt], Rstar, delta_el, delta);
      if (delta > delta_el) {
        // yielded: the unloading curve through (delta_max, F_max), eq 4.15-4.16
        R_c = unloading_radius(Estar, Rstar, delta, F_cn);
        delta_p = plastic_overlap(Estar, R_c, delta, F_cn);
      }
      if (update_history) {
        hist[delta_max_offset] = delta;
        if (delta > delta_el) {
          hist[R_c_offset] = R_c;
          hist[delta_p_offset] = delta_p;
        }
      }
    } else {
      F_cn = unloading_force(Estar, R_c, delta, delta_p);
    }
    const double Fn = F_cn - adhesion_force(R_c, workOfAdhesion[it][jt]);
    sidata.Fn = repulsiveFriction != 0.0 ? F_cn : Fn;
    // for a tangential model with a spring (`tangential history`): no damping (the law has none)
    sidata.kt = tangential_stiffness(Geff[it][jt], R_c, delta, delta_p);
    sidata.gammat = 0.0;

    const double Fn_ = sidata.is_wall ? Fn * sidata.area_ratio : Fn;
    i_forces.delta_F[0] += Fn_ * sidata.en[0];
    i_forces.delta_F[1] += Fn_ * sidata.en[1];
    i_forces.delta_F[2] += Fn_ * sidata.en[2];
    if (!sidata.is_wall) {
      j_forces.delta_F[0] -= Fn_ * sidata.en[0];
      j_forces.delta_F[1] -= Fn_ * sidata.en[1];
      j_forces.delta_F[2] -= Fn_ * sidata.en[2];
    }
  }

  // Surfaces apart: the contact has ended, and the next one starts on the virgin curve
  // (the thesis fixes R_c and delta_p per collision, "at the end of the approach phase").
  // LIGGGHTS calls this only for pairs within a contact distance factor > 1; pairs farther
  // apart have their whole history cleared by patch 0004, walls by fix wall/gran itself.
  // A stretched neck holds on past the geometric contact until it breaks (header comment):
  // decks with necks have the contact distance factor NECK_REACH registered below.
  void surfacesClose(SurfacesCloseData & scdata, ForceData & i_forces, ForceData & j_forces)
  {
    double * const hist = scdata.contact_history;
    if (hist && hist[offset_offset] != 0.0 && !scdata.is_wall) {
      const double r = std::sqrt(scdata.rsq);
      const double delta = scdata.radsum - r + hist[offset_offset];
      if (delta > hist[delta_p_offset]) {
        const int it = scdata.itype, jt = scdata.jtype;
        const double R_c = hist[R_c_offset] > 0.0 ? hist[R_c_offset] : scdata.radi*scdata.radj/scdata.radsum;
        const double Fn = Gaebler::unloading_force(Yeff[it][jt], R_c, delta, hist[delta_p_offset])
                        - Gaebler::adhesion_force(R_c, workOfAdhesion[it][jt]);
        for (int k = 0; k < 3; k++) {
          i_forces.delta_F[k] += Fn * scdata.delta[k] / r;
          j_forces.delta_F[k] -= Fn * scdata.delta[k] / r;
        }
        scdata.has_force_update = true;
        return;
      }
      // broken: falls through and clears
    }
    if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_NORMAL_MODEL;
    if (hist) clear_history(hist);
  }
  // ghost atoms (other ranks' and periodic images) carry neckRatio only when it is communicated:
  // fix property/atom has no border exchange
  void beginPass(SurfacesIntersectData &, ForceData &, ForceData &)
  { if (neckRatio) neckRatio->do_forward_comm(); }
  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

  // ---- property creators (one address across translation units: static members)

  // y_ij = 1.59 min(sigma_y,i, sigma_y,j): the softer body yields first (docs/decisions.md)
  static MatrixProperty * createYieldPressure(PropertyRegistry & registry, const char * caller, bool)
  {
    const int n = registry.max_type();
    FixPropertyGlobal * p = registry.getGlobalProperty("yieldStress", "property/global", "peratomtype", n, 0, caller);
    MatrixProperty * m = new MatrixProperty(n+1, n+1);
    for (int i = 1; i <= n; i++) {
      const double si = p->compute_vector(i-1);
      if (!(si > 0.0)) registry.getLAMMPS()->error->all(FLERR, "model gaebler: yieldStress must be > 0 for every atom type");
      for (int j = 1; j <= n; j++)
        m->data[i][j] = Gaebler::YIELD_PRESSURE_FACTOR * std::min(si, p->compute_vector(j-1));
    }
    return m;
  }

  static ScalarProperty * createRepulsiveFriction(PropertyRegistry & registry, const char * caller, bool)
  {
    ScalarProperty * p = MODEL_PARAMS::createScalarProperty(registry, "repulsiveFriction", caller);
    if (p->data != 0.0 && p->data != 1.0)
      registry.getLAMMPS()->error->all(FLERR, "model gaebler: repulsiveFriction must be 0 (eq 4.18) or 1");
    return p;
  }

  // Gamma_ij = 2 sqrt(gamma_i gamma_j): the work of adhesion (thesis Appendix A, after A.3)
  static MatrixProperty * createWorkOfAdhesion(PropertyRegistry & registry, const char * caller, bool)
  {
    const int n = registry.max_type();
    FixPropertyGlobal * p = registry.getGlobalProperty("surfaceFreeEnergy", "property/global", "peratomtype", n, 0, caller);
    MatrixProperty * m = new MatrixProperty(n+1, n+1);
    for (int i = 1; i <= n; i++) {
      const double gi = p->compute_vector(i-1);
      if (gi < 0.0) registry.getLAMMPS()->error->all(FLERR, "model gaebler: surfaceFreeEnergy must be >= 0 for every atom type");
      for (int j = 1; j <= n; j++)
        m->data[i][j] = 2.0 * std::sqrt(gi * p->compute_vector(j-1));
    }
    return m;
  }

private:
  void clear_history(double * hist) const
  {
    hist[delta_max_offset] = 0.0;
    hist[delta_p_offset] = 0.0;
    hist[R_c_offset] = 0.0;
    hist[offset_offset] = 0.0;
  }

  // a sintered neck of X/D = ratio found at the geometric overlap delta_0 (header comment):
  // the history of a virgin contact loaded to contact radius a_n = ratio 2 R*, shifted so that
  // the neck is at rest, F_cn = F_adh', where it forms
  void form_neck(double Estar, double y, double Rstar, double delta_el, double Gamma,
                 double ratio, double delta_0, double radsum, double * hist)
  {
    using namespace Gaebler;
    if (!(ratio < 1.0)) error->one(FLERR, "model gaebler: neckRatio (X/D) must be < 1");
    const double a_n = 2.0 * ratio * Rstar;
    const double delta_max = a_n * a_n / Rstar;
    const double F_max = loading_force(Estar, y, Rstar, delta_el, delta_max);
    double R_c = Rstar, delta_p = 0.0;
    if (delta_max > delta_el) {
      R_c = unloading_radius(Estar, Rstar, delta_max, F_max);
      delta_p = plastic_overlap(Estar, R_c, delta_max, F_max);
    }
    const double delta_r = std::cbrt(std::pow(adhesion_force(R_c, Gamma) / hertz_stiffness(Estar, R_c), 2));
    const double offset = delta_p + delta_r - delta_0;
    if (delta_r - delta_0 > NECK_REACH * radsum)
      error->one(FLERR, "model gaebler: a sintered neck would break beyond the contact distance it is "
                        "computed to (NECK_REACH); its particles are too small or its adhesion too large");
    hist[delta_max_offset] = delta_max;
    hist[delta_p_offset] = delta_p;
    hist[R_c_offset] = delta_max > delta_el ? R_c : 0.0;
    hist[offset_offset] = offset != 0.0 ? offset : 1e-300;  // a neck's offset is never 0
  }

  // virgin loading curve: Hertz to delta_el, then linear (eq 4.9, 4.13)
  static inline double loading_force(double Estar, double y, double Rstar, double delta_el, double delta)
  {
    const double k = Gaebler::hertz_stiffness(Estar, Rstar);
    if (delta <= delta_el) return Gaebler::hertz_force(k, delta);
    return Gaebler::plastic_loading_force(Gaebler::hertz_force(k, delta_el), y, Rstar, delta, delta_el);
  }

  double ** Yeff;
  double ** Geff;
  double ** yieldPressure;
  double ** elasticLimitCoeff;
  double ** workOfAdhesion;
  int delta_max_offset, delta_p_offset, R_c_offset, offset_offset;
  double repulsiveFriction;
  FixPropertyAtom * neckRatio;
};

} // namespace ContactModels
} // namespace LIGGGHTS

#endif // NORMAL_MODEL_GAEBLER_H_
#endif
