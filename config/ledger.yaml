# Configuration, part 2 of 3: the gap ledger (`make studies`); merged with config/config.yaml
# and config/fouling.yaml and checked as one config (config/README.md).

# The gap ledger (liggghts_inputs/studies/ledger.py, docs/ledger.md): each entry is a hypothesis stated before it was run, and `set`: the config
# changes that test it (merged into the config: maps key by key, everything else replaced). Its
# impacts run with the thesis law on 9, 7 and 5 layers; runs an entry does not change are shared
# with the pipeline. Results: results/tables/ledger.csv, results/figures/ledger.png.
ledger:
  layers: [9, 7, 5]
  cases: [1, 2, 3]
  speeds: [1, 4.5, 8]
  entries:
    reference:
      item: 0
      label: "this package"
      speeds: [1, 2, 3, 4, 4.5, 5, 6, 7, 8]
      hypothesis: "the pipeline as configured: settled bed, Appendix C data, kinetic friction, no spin"
      set: {}
    mu0:
      item: 1
      label: "mu = 0"
      hypothesis: "the thesis's code had no friction (eq 4.18 may not have been used in the bed runs): friction takes energy out of the rebound, so without it the ratios rise"
      speeds: [1, 2, 3, 4, 4.5, 5, 6, 7, 8]
      set: {materials: {steel: {mu: 0.0}, nylon: {mu: 0.0}, perspex: {mu: 0.0}}}
    coulomb_sticking:
      item: 1
      label: "Coulomb friction with sticking"
      hypothesis: "friction that sticks below mu |F_n| (a tangential spring, LIGGGHTS's history model) instead of eq 4.18's purely kinetic friction: a sticking contact stores tangential elastic energy and gives part of it back, so the ratio may rise; it also holds an imperfect bed at rest"
      speeds: [1, 2, 3, 4, 4.5, 5, 6, 7, 8]
      set: {tangential: history}
    spin:
      item: 2
      label: "spin on"
      hypothesis: "the spheres roll: with rotation friction does less work in sliding, so the ratio rises a little"
      set: {spin: true}
    touching:
      item: 3
      label: "touching lattice, no gravity"
      hypothesis: "the thesis's code started from the ideal lattice just touching, without gravity (no preload); the weight's overlaps are tiny against the impact's, so little should change"
      set: {beds: {preparation: touching}}
    unsettled:
      item: 3
      label: "lattice, gravity, not settled"
      hypothesis: "the lattice under gravity with no settling stage: the bed sags while it is hit; at 1 m/s the sag's motion is not small against the impact's"
      set: {beds: {preparation: unsettled}}
    elastic_walls:
      item: 4
      label: "elastic walls and bottom"
      hypothesis: "perspex walls and bottom that cannot yield: the bottom yields under the deepest force chains; the bed's particles carry most of the dissipation, so little should change"
      set: {materials: {perspex: {sigma_y: 1.0e+12}}}
    rigid_bottom:
      item: 4
      label: "rigid bottom"
      hypothesis: "a rigid, elastic bottom (100 x steel's E, no yield): the perspex bottom is compliant; a stiffer one returns the wave sooner and harder"
      set:
        materials: {rigid: {E: 2.15e+13, nu: 0.28, sigma_y: 1.0e+12, rho: 7810, gamma: 0.04, mu: 0.15, d: null}}
        beds: {bottom: rigid}
    frictionless_walls:
      item: 4
      label: "frictionless walls"
      hypothesis: "wall friction: the side walls of a planar bed carry little load, so frictionless walls should change little"
      set: {materials: {perspex: {mu: 0.0}}}
    dt_half:
      item: 7
      label: "time step / 2"
      hypothesis: "the impact's time step (1 % of the Hertz contact time) resolves the contacts; halving it should change nothing beyond the third digit"
      set: {impacts: {dt_fraction: 0.005}}
    dt_quarter:
      item: 7
      label: "time step / 4"
      hypothesis: "as time step / 2"
      set: {impacts: {dt_fraction: 0.0025}}
    settle_longer:
      item: 7
      label: "settling x2, weaker drag"
      hypothesis: "the settling (damped 0.05 s with relaxation time 0.15 ms, then 5 ms undamped) brings the bed to rest; twice as long with half the drag should give the same bed"
      set: {beds: {settle: {t_settle: 0.1, damping_time: 3.0e-4}}}
    settle_gentle:
      item: 7
      label: "settling until at rest, drag 3 ms"
      hypothesis: "the settling of the imperfect beds (items 5, 6: a relaxation time of 3 ms, which lets their spheres slide into place, until the bed's kinetic energy is below 1e-6 N m g d, at most 0.2 s) on the ideal lattice: it should change nothing, so that items 5 and 6 differ from the reference by their beds alone"
      set: {beds: {settle: {t_settle: 0.2, damping_time: 3.0e-3, until_rest: 1.0e-6}}}
    first_separation:
      item: 8
      label: "rebound at first separation"
      hypothesis: "the thesis measured the rebound when the incident first left the bed, not after its last contact: later contacts (the bed catching up) may add or take away speed"
      set: {impacts: {rebound: {separation: first}}}
    speed_ratio:
      item: 8
      label: "rebound speed |v|"
      hypothesis: "the ratio of speeds, not of vertical components: off-centre cases leave sideways too"
      set: {impacts: {rebound: {component: speed}}}
    width30:
      item: 8
      label: "bed 30 wide"
      hypothesis: "the thesis's numerical bed was narrower than 42 particles: the wave reflected from the side walls returns sooner"
      set: {beds: {width: 30}}
    width60:
      item: 8
      label: "bed 60 wide"
      hypothesis: "a wider bed: if the side walls matter, the ratio moves the other way from 30 wide"
      set: {beds: {width: 60}}
    nylon_E_low:
      item: 9
      label: "nylon E = 2.0 GPa"
      hypothesis: "nylon's Young's modulus spans about 2 to 4 GPa between grades and with moisture (Appendix C: 3.2 GPa): a softer bed yields less (the yield overlap grows as (sigma_y / E)^2)"
      set: {materials: {nylon: {E: 2.0e+9}}}
    nylon_E_high:
      item: 9
      label: "nylon E = 4.0 GPa"
      hypothesis: "the stiff end of that range: more yield, lower ratios"
      set: {materials: {nylon: {E: 4.0e+9}}}
    nylon_rho_low:
      item: 9
      label: "nylon rho = 1130"
      hypothesis: "nylon 6's density 1130 kg/m^3 against Appendix C's 1150: under 2 % of the bed's mass, so little should change"
      set: {materials: {nylon: {rho: 1130}}}
    elastic_bed:
      item: 9
      label: "elastic bed (no nylon yield)"
      hypothesis: "the thesis's bed particles never yielded (a yield stress not used, or much higher): the speed dependence of the ratio comes from plastic dissipation in the bed, so it flattens"
      speeds: [1, 2, 3, 4, 4.5, 5, 6, 7, 8]
      set: {materials: {nylon: {sigma_y: 1.0e+12}}}
    elastic_bed_mu0:
      item: 9
      label: "elastic bed, mu = 0"
      hypothesis: "both of the largest levers together: no yield in the bed and no friction"
      speeds: [1, 2, 3, 4, 4.5, 5, 6, 7, 8]
      set: {materials: {nylon: {sigma_y: 1.0e+12, mu: 0.0}, steel: {mu: 0.0}, perspex: {mu: 0.0}}}
    elastic_bed_sticking:
      item: 9
      label: "elastic bed, sticking friction"
      hypothesis: "a 2007 DEM code with the common spring-slider friction and beds that never yield: the two entries that raise the 5-layer ratio and flatten its fall with speed, together"
      speeds: [1, 2, 3, 4, 4.5, 5, 6, 7, 8]
      set: {tangential: history, materials: {nylon: {sigma_y: 1.0e+12}}}
    incident_rho:
      item: 9
      label: "incident rho = 7850"
      hypothesis: "the incident's density as a handbook's carbon steel (7850 kg/m^3) against Appendix C's 7810: half a percent of its mass, no visible change"
      set: {materials: {steel: {rho: 7850}}}
    imperfect:
      item: 6
      label: "imperfect beds (10)"
      hypothesis: "a real bed is not a perfect lattice: diameters scatter (assumed: standard deviation 0.5 % of d, 25 um, the order of commercial plastic balls' tolerance), and the spheres then sit where their sizes put them, with gaps; force chains branch, the ratio of each impact scatters as the experiment's do, and its mean may move"
      set: {beds: {imperfect: {size_sd: 0.005, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]},
                    settle: {t_settle: 0.2, damping_time: 3.0e-3, until_rest: 1.0e-6}}}
    imperfect_fine:
      item: 6
      label: "imperfect beds, sd 0.1 % (10)"
      hypothesis: "how the imperfect beds' ratios depend on the tolerance: a five times tighter one (5 um on 5 mm, precision-ground balls); if the ratio returns to the lattice's, the perfect lattice is only the limit of a tight tolerance"
      set: {beds: {imperfect: {size_sd: 0.001, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]},
                    settle: {t_settle: 0.2, damping_time: 3.0e-3, until_rest: 1.0e-6}}}
    gap105:
      item: 5
      label: "quasi-2D, gap 1.05 d (10)"
      hypothesis: "the experiment's container: front and back walls a little more than one diameter apart, the imperfect beds of item 6 placed at random across the gap (a perfect bed would never leave its plane); the spheres' wall contacts and out-of-plane motion take energy the planar bed keeps"
      set: {beds: {gap: 1.05, imperfect: {size_sd: 0.005, jitter: 0.05, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]},
                    settle: {t_settle: 0.2, damping_time: 3.0e-3, until_rest: 1.0e-6}}}
    gap12:
      item: 5
      label: "quasi-2D, gap 1.2 d (10)"
      hypothesis: "a wider gap: more room to leave the plane, a looser bed"
      set: {beds: {gap: 1.2, imperfect: {size_sd: 0.005, jitter: 0.2, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]},
                    settle: {t_settle: 0.2, damping_time: 3.0e-3, until_rest: 1.0e-6}}}
