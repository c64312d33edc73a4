# Configuration of the bed-impact DEM workflow, part 1 of 3: the thesis's own study (`make
# figures`). config/ledger.yaml (the gap ledger) and config/fouling.yaml (the fouling study) are
# the other parts; the Snakefile and liggghts_inputs.config merge the three and check them as one
# config against config/schema.yaml (every key described there, with its default; a table of
# them in config/README.md) before any run starts.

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
  # (Appendix C prints perspex's 1180, docs/decisions.md); gamma 0.027 J/m^2 calibrated on one experiment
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
  # what of it is stored: in every stretch of frames in which it touches something, or touches
  # nothing, the first, the last and every keep_every-th (every change of contact state and the
  # last frame stay exact, so no summary moves: bench/dump_rate.py)
  keep_every: 50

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
