# Configuration of the bed-impact DEM workflow. Every key is described, with
# its default, in config/schema.yaml; `snakemake` checks this file against it
# before any run starts.

# Materials (thesis Appendix C). A new material is a new entry here, no code.
#   E [Pa], nu [-], sigma_y [Pa], rho [kg/m^3], gamma [J/m^2], mu [-], d [m]
# d is the particle diameter (null for a wall material).
materials:
  steel:        {E: 2.15e+11, nu: 0.28, sigma_y: 2.0e+9,  rho: 7810, gamma: 0.16, mu: 0.20, d: 5.0e-3}
  steel_100Cr6: {E: 2.15e+11, nu: 0.28, sigma_y: 2.60e+9, rho: 7870, gamma: 0.16, mu: 0.20, d: 20.0e-3}
  nylon:        {E: 3.20e+9,  nu: 0.33, sigma_y: 86.0e+6, rho: 1150, gamma: 0.04, mu: 0.15, d: 5.0e-3}
  perspex:      {E: 3.25e+9,  nu: 0.35, sigma_y: 76.0e+6, rho: 1180, gamma: 0.04, mu: 0.15, d: null}
  # bottoms for the compliant-bottom sweep: perspex with a lower Young's modulus, down to
  # 1 MPa, the order of soft foam rubber (flexible polymer foams: 0.01-10 MPa; Gibson &
  # Ashby, Cellular Solids, 2nd ed., 1997). The thesis gives no foam properties.
  bottom_E1e9:  {E: 1.0e+9,  nu: 0.35, sigma_y: 76.0e+6, rho: 1180, gamma: 0.04, mu: 0.15, d: null}
  bottom_E1e8:  {E: 1.0e+8,  nu: 0.35, sigma_y: 76.0e+6, rho: 1180, gamma: 0.04, mu: 0.15, d: null}
  bottom_E3e7:  {E: 3.0e+7,  nu: 0.35, sigma_y: 76.0e+6, rho: 1180, gamma: 0.04, mu: 0.15, d: null}
  bottom_E1e7:  {E: 1.0e+7,  nu: 0.35, sigma_y: 76.0e+6, rho: 1180, gamma: 0.04, mu: 0.15, d: null}
  bottom_E3e6:  {E: 3.0e+6,  nu: 0.35, sigma_y: 76.0e+6, rho: 1180, gamma: 0.04, mu: 0.15, d: null}
  bottom_E1e6:  {E: 1.0e+6,  nu: 0.35, sigma_y: 76.0e+6, rho: 1180, gamma: 0.04, mu: 0.15, d: null}
  # micron bronze (thesis Appendix C, 3.1; the fouling study): rho from Table 3.1's kinetic energies
  # (Appendix C prints perspex's 1180, SPEC 2); gamma 0.027 J/m^2 calibrated on one experiment
  # (fouling.calibration; results/tables/fouling_calibration.csv), mu 0.3 assumed (fouling below)
  bronze:       {E: 1.29e+11, nu: 0.35, sigma_y: 3.0e+8, rho: 8960, gamma: 0.027, mu: 0.3, d: 29.0e-6}
  bronze_plate: {E: 1.29e+11, nu: 0.35, sigma_y: 3.0e+8, rho: 8960, gamma: 0.027, mu: 0.3, d: null}

# Contact laws of the single-collision figures (Figs 4.1, 4.4, 4.5, restitution): the thesis
# law (`gaebler`, custom_contact/) and LIGGGHTS's stock `hertz`; `hooke` and `thornton_ning` are
# known too (the law comparison below runs all four).
laws: [gaebler, hertz]

# Coefficient of restitution given to the stock laws: `calibrated` (the thesis law's own
# two-particle restitution of each material pair at restitution_reference_speed, so the laws
# agree at that speed), one number for every pair, or a map {"a-b": e}.
stock_restitution: calibrated
restitution_reference_speed: 4.5
# Stock hooke's characteristicVelocity [m/s]: its spring is the Hertz stiffness of the pair at this
# speed, so its contact time equals Hertz's (eq 4.4) at this speed only and does not change with v.
hooke_characteristic_velocity: 4.5

# Friction coefficient of a pair: `min` takes the lower of the two materials' mu;
# entries in friction_pairs ("a-b": mu) override it for one pair.
friction_rule: min
friction_pairs: {}

# The thesis law's friction: kinetic_coulomb (eq 4.18: purely kinetic, regularized so that one
# step cannot reverse the sliding; the thesis) or history (LIGGGHTS's Coulomb friction with
# sticking: a tangential spring of Mindlin's stiffness 8 G* a up to mu |F_n|). Stock laws: history.
tangential: kinetic_coulomb

# Spin: false reproduces the thesis (no rotation integrated), true is LIGGGHTS's normal behaviour.
spin: false

# Time step as a fraction of the pair's Hertz contact time at the impact speed (eq 4.4).
dt_fraction: 0.002

# The highest impact speed [m/s] a run may be asked for, in a target path or a speed list (a guard
# against a mistyped target; the thesis's speeds reach 10 m/s).
max_speed: 50.0

# Single collisions behind Figs 4.1, 4.4, 4.5 and the restitution figure.
collisions:
  # Fig 4.1 and restitution: pairs "a-b", speeds [m/s]
  contact_time_pairs: [steel-nylon, nylon-nylon, steel_100Cr6-steel_100Cr6]
  speeds: [0.5, 1, 1.5, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  restitution_pairs: [steel-nylon, nylon-nylon]
  restitution_speeds: [0.1, 0.2, 0.3, 0.5, 0.75, 1, 1.5, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  # Figs 4.4 and 4.5: one pair at an elastic and an elastic-plastic speed
  energy_pair: nylon-nylon
  energy_speeds: [1.5, 10]

# Beds of particles (thesis 4.2.2): orthorhombic stack of `width` particles in odd layers
# (width - 1 in even ones) of `material` in a container of `wall`, hit by `incident`.
beds:
  material: nylon
  wall: perspex
  incident: steel
  width: 42
  layers: [9, 7, 5]
  laws: [gaebler]
  # settling (once per bed and law): time step [s], relaxation time m/c of the temporary
  # drag c [s], damped and undamped durations [s]
  settle: {dt: 1.0e-6, damping_time: 1.5e-4, t_settle: 0.05, t_check: 0.005}

# Impacts on the beds (Figs 4.9, 4.10): cases (1: centre-on, 2: hollow, 3: alpha = 75 deg),
# speeds [m/s]; the time step is dt_fraction of the incident-bed Hertz contact time at
# the speed; a run ends t_free [s] after the incident's last contact (checked every t_check [s]).
impacts:
  cases: [1, 2, 3]
  speeds: [1, 2, 3, 4, 5, 6, 7, 8]
  dt_fraction: 0.01
  t_free: 2.0e-3
  t_check: 2.5e-4
  # the incident's dump: every step while it touches anything or moves down, every free_every steps
  # while it flies up free (every separation, and every contact begun on the way down, stays exact; bench/dump_rate.py)
  free_every: 50

# Picture sequences: frames of the whole bed every `every` [s] until `until` [s] after impact.
sequences:
  positions: {every: 8.0e-3, until: 88.0e-3}   # Figs 4.7 and G.1
  vectors: {every: 5.0e-5, until: 5.0e-4}      # Fig 4.8
  at8ms: {every: 8.0e-3, until: 8.0e-3}         # Fig 4.12 and the region counts
  history: {every: 0, until: 6.0e-4, contacts: true}   # Fig 4.11: every step, with contact forces
  bottom: {every: 2.0e-5, until: 2.0e-3}        # the compliant-bottom energies
  impact3d: {every: 5.0e-4, until: 1.5e-3}      # the three-dimensional bed's picture

# What the figures show
figures:
  positions: {v: 4.5, layers: 9, cases: [1, 3]}   # Fig 4.7 (case 1), G.1 (case 3)
  vectors: {v: 4.5, layers: 9, case: 1}           # Fig 4.8
  regions:                                        # Fig 4.12, counterparts of Figs 3.14, 3.19
    speeds_9_layers: [2.6, 4.5, 7.5]
    layers_at: {v: 5.8, layers: [9, 7, 5]}
    case: 1
    # a particle moves if |v_z| exceeds this fraction of the impact speed
    moving_fraction: 0.01
  # a three-dimensional bed cut open through the impact point (results/figures/bed3d.png): a
  # hexagonal close packed nylon bed of 12 x 12 x 6 particles in the perspex box
  bed3d: {law: gaebler, bed: nylon-12x12x6, incident: steel, case: 1, v: 4.5, sequence: impact3d}

# The steel bed (thesis 4.2.3, Fig 4.11): a 20 mm steel particle hitting the middle top particle
# of a 5x1x3 rectangular bed of 20 mm steel in the perspex container.
steel_bed:
  bed: steel_100Cr6-5x1x3-rect
  incident: steel_100Cr6
  v: 2.7
  laws: [gaebler, hertz, hooke, thornton_ning]

# MPI ranks of the bed runs (settling, impacts, sequences); single collisions run serially.
# Each run on several ranks is a Snakemake job with resources mpi=<launcher>, tasks=<ranks>,
# cpus_per_task=1 and as many threads, so a cluster executor can map it. The launcher `auto` is
# srun inside a SLURM job and OpenMPI's mpirun elsewhere. A planar bed is cut along x, a deep one
# into columns.
mpi:
  launcher: auto
  ranks: 1                # every bed, unless one of the two below says otherwise
  beds: {}                # bed label -> ranks, e.g. {nylon-42x1x9: 2}
  particles_per_rank: 0   # > 0: one rank per this many particles (0: off) ...
  max_ranks: 2            # ... up to this many

# Studies on the pipeline's settled thesis-law beds (postprocess/studies.py): friction and
# adhesion switched off in the impact, spin off and on.
studies:
  friction:
    layers: [9, 7, 5]
    case: 1
    speeds: [1.0, 8.0]

# The bottom (thesis 3.2.3): the 5 mm steel particle on the bare perspex bottom (0 layers,
# Fig 3.18d; a sphere-wall collision), and the 9-layer nylon bed on bottoms of decreasing
# stiffness (Fig 3.20), case 1 at 4.5 m/s.
bottom:
  bare: {incident: steel, wall: perspex, speeds: [1, 2, 3, 4, 5, 6, 7, 8]}
  compliant:
    layers: 9
    v: 4.5
    case: 1
    bottoms: [perspex, bottom_E1e9, bottom_E1e8, bottom_E3e7, bottom_E1e7, bottom_E3e6, bottom_E1e6]

# The contact laws side by side (all runs also exist per law under results/).
comparison:
  laws: [gaebler, hertz, hooke, thornton_ning]
  # restitution vs speed; steel-perspex is the sphere on the perspex wall
  restitution_pairs: [steel-nylon, nylon-nylon, steel-perspex]
  restitution_speeds: [0.1, 0.2, 0.3, 0.5, 1, 2, 3, 4.5, 6, 8, 10]
  # velocity ratio on the beds: impacts.cases at impacts.speeds plus these
  extra_bed_speeds: [4.5]
  # speeds of the comparison table
  table_speeds: [1, 4.5, 8]
  # the bed 8 ms after impact, per law
  snapshot: {v: 4.5, layers: 9, case: 1}

# Oblique single collisions (results/oblique/, results/figures/oblique.png): speed v at each angle
# from the contact normal, against rigid-body Coulomb theory; spin and tangential as above.
oblique:
  laws: [gaebler]
  pairs: {sphere-wall: [steel-perspex], sphere-sphere: [nylon-nylon]}
  v: 2.0
  angles: [2, 5, 10, 15, 20, 25, 30, 35, 40, 50, 60, 70, 80]

# The gap ledger (liggghts_inputs/ledger.py, README "Why the thesis's DEM, its experiment and this
# package disagree"): each entry is a hypothesis stated before it was run, and `set`: the config
# changes that test it (merged into this file: maps key by key, everything else replaced). Its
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
      label: "settling 0.2 s, drag 3 ms"
      hypothesis: "the settling of the imperfect beds (items 5, 6: 0.2 s with a relaxation time of 3 ms, which lets their spheres slide into place) on the ideal lattice: it should change nothing, so that items 5 and 6 differ from the reference by their beds alone"
      set: {beds: {settle: {t_settle: 0.2, damping_time: 3.0e-3}}}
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
                    settle: {t_settle: 0.2, damping_time: 3.0e-3}}}
    imperfect_fine:
      item: 6
      label: "imperfect beds, sd 0.1 % (10)"
      hypothesis: "how the imperfect beds' ratios depend on the tolerance: a five times tighter one (5 um on 5 mm, precision-ground balls); if the ratio returns to the lattice's, the perfect lattice is only the limit of a tight tolerance"
      set: {beds: {imperfect: {size_sd: 0.001, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]},
                    settle: {t_settle: 0.2, damping_time: 3.0e-3}}}
    gap105:
      item: 5
      label: "quasi-2D, gap 1.05 d (10)"
      hypothesis: "the experiment's container: front and back walls a little more than one diameter apart, the imperfect beds of item 6 placed at random across the gap (a perfect bed would never leave its plane); the spheres' wall contacts and out-of-plane motion take energy the planar bed keeps"
      set: {beds: {gap: 1.05, imperfect: {size_sd: 0.005, jitter: 0.05, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]},
                    settle: {t_settle: 0.2, damping_time: 3.0e-3}}}
    gap12:
      item: 5
      label: "quasi-2D, gap 1.2 d (10)"
      hypothesis: "a wider gap: more room to leave the plane, a looser bed"
      set: {beds: {gap: 1.2, imperfect: {size_sd: 0.005, jitter: 0.2, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]},
                    settle: {t_settle: 0.2, damping_time: 3.0e-3}}}

# The fouling layer (thesis 3.1, liggghts_inputs/fouling.py, postprocess/fouling.py): micron bronze
# particles of three sieved batches hitting a powdery bed poured from batch b1, straight down, an
# ensemble of random points and drawn diameters at each speed; each impact classified as stick,
# bounce and removal (results/tables/fouling_*.csv, results/figures/fouling_*.png).
fouling:
  law: gaebler
  tangential: kinetic_coulomb
  # the load of the Coulomb limit: `net` (eq 4.18: mu |F_cn + F_adh|, which vanishes at an adhesive
  # contact at rest, so that an adhesive bed has no friction and flows like a liquid) or `repulsive`
  # (mu F_cn, as the JKR-based DEM of adhesive powders; not the thesis): README, "the fouling layer"
  friction_load: repulsive
  spin: false
  # bronze (thesis Appendix C; rho 8960 from Table 3.1's energies, SPEC 2). Its surface energy and
  # friction are not given: gamma is calibrated on one experiment (the 52 um removal onset, variants
  # gamma_* below; README), mu = 0.3 is assumed (dry metal on metal is 0.2-0.5)
  material: bronze
  bottom: bronze_plate
  # the batches of thesis 3.1.2: mean and standard deviation of the diameter [m]
  batches:
    b1: {mean: 29.0e-6, sd: 3.3e-6}
    b2: {mean: 52.0e-6, sd: 4.7e-6}
    b3: {mean: 75.0e-6, sd: 4.6e-6}
  bed_batch: b1
  # poured beds, periodic in x and y: particles, width (and depth) of the periodic cell in mean diameters
  beds:
    w12: {particles: 1200, width: 12}
  bed: w12
  # the pour (stock elastic hertz, a drag): gravity [m/s^2], duration and drag relaxation time in fall
  # times sqrt(d / gravity); then relax_fall_times with the gravity lowered geometrically to
  # relax_gravity (the contacts unload quasi-statically, to overlaps below the law's elastic limit but
  # above the 1e-12 m at which a micron bed's contacts under 9.81 m/s^2 open by noise; the settling's
  # adhesion then holds them) with the same drag
  pour: {gravity: 9.81e+5, fall_times: 60.0, damping_fall_times: 2.0, relax_fall_times: 5.0, relax_gravity: 300.0,
         classes: 7, insert_fraction: 0.3}
  # the thesis law's settling under 9.81 m/s^2: drag relaxation time (a few times a contact's critical
  # one: its adhesion pulls the contacts in with little overshoot), damped and undamped durations [s];
  # the bed is at rest if its kinetic energy is below rest_fraction of the smallest incident's
  settle: {damping_time: 1.0e-7, t_settle: 1.0e-4, t_check: 2.0e-5, rest_fraction: 0.1}
  # impact speeds [m/s]: log-spaced from min to max (or a list)
  speeds: {min: 0.05, max: 5.0, n: 9}
  ensemble: 20
  # one time step: this fraction of the Hertz contact time of two of the bed's smallest particles at
  # dt_speed [m/s] (at least the highest impact speed of every map)
  dt_fraction: 0.05
  dt_speed: 5.0
  # a run ends t_free [s] after the incident's last contact (checked every t_check), at most t_max
  impact: {t_free: 1.0e-5, t_check: 5.0e-7, t_max: 5.0e-5, incident_every: 20}
  # a body out of contact with the bed leaves it if it moves up fast enough to rise `rise` bed
  # diameters (ballistically, under gravity; no force acts out of contact)
  classify: {rise: 1.0}
  # the calibration of gamma (variants gamma* below): the surface energy at which `phenomenon`'s
  # probability for `batch` at `speed` is `probability` (interpolated in log gamma between variants)
  calibration: {batch: b2, speed: 0.53, phenomenon: removal, probability: 0.1,
                variants: [gamma0005, gamma001, gamma002, gamma005]}
  # the picture of a removal (results/figures/fouling_removal.png): the first member of this batch at
  # the map's highest speed that removed particles
  picture: {batch: b2}
  # the batches of the regime map (null: all)
  map_batches: null
  # MPI ranks of each run (1: the two cores run two impacts at a time)
  ranks: 1
  # sintered necks (thesis 3.1.4; model gaebler's neckRatio, custom_contact/README): the X/D of the
  # necks every contact of the settled bed becomes at the impact's start (null: a powdery bed), and
  # the thickness of the sintered top layer in bed mean diameters (null: the whole bed)
  sinter: {neck_ratio: null, layer: null}
  # the sintered bed's figure (results/figures/fouling_sintered.png): these variants beside 3.1.4
  sintered_figure: {variants: [sintered, sintered_top, powdery52]}
  # variants: config changes (materials and fouling keys) under a name, each its own regime map
  # (results/fouling/<name>/). The gamma* variants (gamma0005: 0.005 J/m^2, ...) calibrate bronze's surface energy on ONE
  # experiment, the onset of removal by 52 um incidents at 0.53 m/s (thesis 3.1.3, Table 3.1): the
  # configured gamma is where the removal probability at 0.53 m/s falls to 0.1
  # (results/tables/fouling_calibration.csv); the other batches are then predictions.
  variants:
    gamma0005:
      label: "gamma = 0.005 J/m^2"
      purpose: "calibration of gamma on the 52 um removal onset"
      set:
        materials: {bronze: {gamma: 0.005}, bronze_plate: {gamma: 0.005}}
        fouling: {map_batches: [b2], speeds: [0.3, 0.53, 0.96]}
    gamma001:
      label: "gamma = 0.01 J/m^2"
      purpose: "calibration of gamma on the 52 um removal onset"
      set:
        materials: {bronze: {gamma: 0.01}, bronze_plate: {gamma: 0.01}}
        fouling: {map_batches: [b2], speeds: [0.3, 0.53, 0.96]}
    gamma002:
      label: "gamma = 0.02 J/m^2"
      purpose: "calibration of gamma on the 52 um removal onset"
      set:
        materials: {bronze: {gamma: 0.02}, bronze_plate: {gamma: 0.02}}
        fouling: {map_batches: [b2], speeds: [0.3, 0.53, 0.96]}
    gamma005:
      label: "gamma = 0.05 J/m^2"
      purpose: "calibration of gamma on the 52 um removal onset"
      set:
        materials: {bronze: {gamma: 0.05}, bronze_plate: {gamma: 0.05}}
        fouling: {map_batches: [b2], speeds: [0.3, 0.53, 0.96]}
    # the reference of the variants below: the configured study, 52 um at 0.53 and 0.96 m/s
    reference:
      label: "as configured"
      purpose: "the reference of the size and parameter variants"
      set:
        fouling: {map_batches: [b2], speeds: [0.53, 0.96]}
    # the bed's size: doubling its width (4 x the particles) or its depth changes no outcome
    # probability by more than its statistical error (52 um at 0.53 m/s, where removal begins: the
    # map's most sensitive point)
    wide:
      label: "bed twice as wide (24 x 24 diameters, 4800 particles)"
      purpose: "size convergence"
      set:
        fouling: {beds: {w24: {particles: 4800, width: 24}}, bed: w24, map_batches: [b2], speeds: [0.53]}
    deep:
      label: "bed twice as deep (2400 particles)"
      purpose: "size convergence"
      set:
        fouling: {beds: {w12deep: {particles: 2400, width: 12}}, bed: w12deep, map_batches: [b2], speeds: [0.53]}
    # the same two with the pour's relaxation four times as slow (20 fall times): the deep bed's
    # contacts open in the configured 5 (its bed summary's connected fraction says so)
    ref_relax20:
      label: "as configured, relaxation over 20 fall times"
      purpose: "size convergence: reference of deep_relax20; porosity: reference of dense and loose"
      set:
        fouling: {pour: {relax_fall_times: 20.0}, map_batches: [b2], speeds: [0.53, 0.96]}
    deep_relax20:
      label: "bed twice as deep, relaxation over 20 fall times"
      purpose: "size convergence"
      set:
        fouling: {pour: {relax_fall_times: 20.0}, beds: {w12deep: {particles: 2400, width: 12}}, bed: w12deep,
                  map_batches: [b2], speeds: [0.53]}
    # parameter study: bronze's friction, which the thesis does not give
    mu01:
      label: "mu = 0.1"
      purpose: "parameter study: friction"
      set:
        materials: {bronze: {mu: 0.1}, bronze_plate: {mu: 0.1}}
        fouling: {map_batches: [b2], speeds: [0.53, 0.96]}
    mu05:
      label: "mu = 0.5"
      purpose: "parameter study: friction"
      set:
        materials: {bronze: {mu: 0.5}, bronze_plate: {mu: 0.5}}
        fouling: {map_batches: [b2], speeds: [0.53, 0.96]}
    # parameter study: the bed's porosity, set by how it is poured (the impacts keep bronze's mu = 0.3;
    # both relax over 20 fall times, as ref_relax20, their reference): poured without friction
    # the particles pack densest; with mu = 1 and a drag that lets them arrive slowly, loosest
    dense:
      label: "denser bed: poured without friction"
      purpose: "parameter study: porosity"
      set:
        fouling: {pour: {mu: 0.0, relax_fall_times: 20.0}, map_batches: [b2], speeds: [0.53, 0.96]}
    loose:
      label: "looser bed: poured with mu = 1 and a strong drag"
      purpose: "parameter study: porosity"
      set:
        fouling: {pour: {mu: 1.0, damping_fall_times: 0.2, relax_fall_times: 20.0}, map_batches: [b2],
                  speeds: [0.53, 0.96]}
    # parameter study: a bronze that yields later (micron particles are often harder than the bulk;
    # the thesis's 300 MPa is a bulk value): does the incident then bounce?
    sigma3:
      label: "sigma_y x 3 (0.9 GPa)"
      purpose: "parameter study: yield stress"
      set:
        materials: {bronze: {sigma_y: 9.0e+8}, bronze_plate: {sigma_y: 9.0e+8}}
        fouling: {map_batches: [b2], speeds: [0.53, 0.96]}
    # the sintered bed of thesis 3.1.4: 52 um particles joined by necks of X/D = 0.24, hit by 52 um
    # particles; gamma as calibrated above (a prediction). The thesis suspects its sample was
    # sintered only on top (a hole after the impacts): sintered_top has necks in the top two
    # diameters only, on a powdery bed; powdery52 is the same bed without necks. The bed of 52 um
    # particles relaxes over 20 fall times: over the configured 5, a tenth of its particles end
    # apart from the plate's cluster (and would not be sintered to anything)
    sintered:
      label: "sintered bed (52 um, X/D = 0.24)"
      purpose: "sintered bed (thesis 3.1.4)"
      set:
        fouling: {bed_batch: b2, beds: {s12: {particles: 1200, width: 12}}, bed: s12, pour: {relax_fall_times: 20.0},
                  sinter: {neck_ratio: 0.24}, map_batches: [b2], speeds: {min: 0.1, max: 5.0, n: 7}}
    sintered_top:
      label: "sintered top layer (2 diameters) on a powdery bed"
      purpose: "sintered bed (thesis 3.1.4): the sample the thesis suspects"
      set:
        fouling: {bed_batch: b2, beds: {s12: {particles: 1200, width: 12}}, bed: s12, pour: {relax_fall_times: 20.0},
                  sinter: {neck_ratio: 0.24, layer: 2.0}, map_batches: [b2], speeds: {min: 0.1, max: 5.0, n: 7}}
    powdery52:
      label: "powdery bed of 52 um particles"
      purpose: "sintered bed (thesis 3.1.4): the same bed without necks"
      set:
        fouling: {bed_batch: b2, beds: {s12: {particles: 1200, width: 12}}, bed: s12, pour: {relax_fall_times: 20.0},
                  map_batches: [b2], speeds: {min: 0.1, max: 5.0, n: 7}}
