# Configuration, part 3 of 3: the fouling study (`make studies`); merged with config/config.yaml
# and config/ledger.yaml and checked as one config (config/README.md).

# The fouling layer (thesis 3.1, docs/fouling.md; liggghts_inputs/studies/fouling.py, postprocess/fouling.py): micron bronze
# particles of three sieved batches hitting a powdery bed poured from batch b1, straight down, an
# ensemble of random points and drawn diameters at each speed; each impact classified as stick,
# bounce and removal (results/tables/fouling_*.csv, results/figures/fouling_*.png).
fouling:
  law: gaebler
  tangential: kinetic_coulomb
  # the load of the Coulomb limit: `net` (eq 4.18: mu |F_cn + F_adh|, which vanishes at an adhesive
  # contact at rest, so that an adhesive bed has no friction and flows like a liquid) or `repulsive`
  # (mu F_cn, as the JKR-based DEM of adhesive powders; not the thesis): docs/fouling.md
  friction_load: repulsive
  spin: false
  # bronze (thesis Appendix C; rho 8960 from Table 3.1's energies, docs/decisions.md). Its surface energy and
  # friction are not given: gamma is calibrated on one experiment (the 52 um removal onset, variants
  # gamma_* below; docs/fouling.md), mu = 0.3 is assumed (dry metal on metal is 0.2-0.5)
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
  # the incidence: straight down (thesis 3.1.3: "under an angle of ninety degrees"), or tilted at random
  # (each member's horizontal velocity normal, standard deviation v tan(spread_deg); v stays vertical)
  incidence: {spread_deg: 0.0}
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
  # a run ends t_free [s] after the incident's last contact (checked every t_check), at t_max, or once
  # its outcome is decided: after the first contact, every atom for quiet_time either slower than
  # quiet_fraction of sqrt(2 g rise d) (the speed that lifts a body `rise` mean bed diameters: classify
  # below; at half of it a body has a quarter of the energy it needs) or above the bed and moving up
  # (docs/fouling.md; bench/quiet_end.py compares the map's outcomes under two rules); incident_every:
  # the incident's dump interval [steps], 0: none (the classification reads the final state only)
  impact: {t_free: 1.0e-5, t_check: 5.0e-7, t_max: 5.0e-5, incident_every: 0,
           quiet_fraction: 0.5, quiet_time: 2.0e-6}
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
  # the picture of a bounce (results/figures/fouling_bounce.png): this variant's first member of `batch`
  # at the speed where most of its incidents bounced, run again for its first `window` [s] (its contact;
  # the whole run is mostly the free flight after it) with `frames` full-bed frames
  bounce_picture: {variant: sintered, batch: b2, frames: 12, window: 3.0e-6}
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
  # the mechanism study (`make mechanisms`; docs/fouling.md, "What makes a bed give the incident
  # back"): the variants below whose purpose is "mechanism", each a hypothesis written before its run,
  # beside the configured study (main), at the main map's two speeds inside every batch's bounce window
  # of the experiment (0.5 and 0.889 m/s; results/tables/fouling_mechanisms.csv), and the single contact of
  # each batch with the plate and a bed particle (liggghts_inputs/runs/single_contact.py)
  mechanisms:
    # the speeds of the table (every entry maps at least these)
    speeds: &mechanism_speeds [0.5, 0.889]
    # the entries mapped at every speed of the main map, their regime maps beside the configured study's
    # and their edges located (results/figures/fouling_mechanism_maps.png, tables/fouling_mechanism_edges.csv)
    maps: [elastic_bed]
    entries: [main, elastic_bed, bonded_elastic_bed, history_spin, rolling, thornton_ning,
              compacted, deposited, dt_half, sintered_mech, sintered_history_spin, sintered_elastic]
    # the entries on the sintered bed, compared with 3.1.4 (the incident always bounced)
    sintered: [sintered_mech, sintered_history_spin, sintered_elastic]
    # the single contact: these laws, these batches' incidents (null: all), the engine's bisection of the
    # sticking velocity to `rel` of the speed, and `grid_points` speeds of e(v)
    single_contact: {laws: [gaebler, thornton_ning], batches: null, rel: 0.01, grid_points: 12}
  # the deposition kernel (postprocess/kernel.py; docs/fouling.md, "The deposition kernel"): for a
  # variant's map (main: in `make studies`; the bed-history study's best entry: in `make history`), per
  # batch and speed P(stick), the removed and the net deposited mass per impact with their intervals
  # (`bootstrap` resamples), the closed forms fitted to them, and their expectation over `flows` (and,
  # in the figure, over each batch's sizes at log-normal speeds of `spread` times their mean)
  kernel:
    bootstrap: 200
    draws: 20000
    spread: 0.3
    flows:
      slow_fine: {speeds: {lognormal: {mean: 0.3, sd: 0.1}}, sizes: {lognormal: {mean: 3.0e-5, sd: 8.0e-6}}}
      fast_fine: {speeds: {lognormal: {mean: 1.5, sd: 0.5}}, sizes: {lognormal: {mean: 3.0e-5, sd: 8.0e-6}}}
      slow_coarse: {speeds: {lognormal: {mean: 0.3, sd: 0.1}}, sizes: {lognormal: {mean: 7.0e-5, sd: 1.5e-5}}}
      fast_coarse: {speeds: {lognormal: {mean: 1.5, sd: 0.5}}, sizes: {lognormal: {mean: 7.0e-5, sd: 1.5e-5}}}
  # the bed-history study (`make history`; docs/fouling.md, "Beds with a history"): beds whose contacts
  # have already yielded, each an entry of the variants below whose purpose is "bed history", beside
  # the configured (fresh) bed, at `speeds` for every batch (results/tables/fouling_history.csv), and
  # the beds' own history (results/tables/fouling_history_beds.csv, results/figures/fouling_history_beds.png)
  history:
    speeds: *mechanism_speeds
    # the entry whose deposition kernel the study writes: the first in which incidents both bounce and
    # remove particles for every batch, at every speed of the main map (docs/fouling.md, "The yield
    # stress and the incidence")
    best: pressed1M_yield2_map
    entries: [main, pressed300, pressed1k, pressed3k, pressed10k, pressed30k, pressed100k, pressed1M, pressed3M,
              pressed1M_yield2, pressed1M_yield4, pressed1M_tilted, pressed1M_yield2_map]
    # the calibration plane (results/tables/fouling_plane.csv, results/figures/fouling_plane.png): the
    # surface energy (factors of the configured 0.027 J/m^2, of the bed and the incidents) times the
    # consolidation stress, each batch at the experiment's three observations of it (thesis 3.1.3,
    # Figs 3.5-3.7: its bounce onset, its removal onset and its bounce window's end), 20 impacts a
    # speed for the 52 um batch the plane calibrates on, 10 for the two it predicts. The stresses
    # are where pressing gave bounce (1 and 3 MPa) and one below; the factors lower the adhesion that
    # held every pressed bed's particles against removal
    plane:
      gamma: [0.25, 0.5, 1.0]
      stress: [3.0e+5, 1.0e+6, 3.0e+6]
      press: {time: 1.0e-3}
      level: 0.1
      calibrate: b2
      hypothesis: "pressing to 1-3 MPa lets the bed give the incident back but its necks (adhesion over the larger unloading radius) hold every particle; a lower surface energy weakens the necks more than it helps the incident stick, so at some factor below 1 and a stress near 1 MPa the 52 um incident bounces from 0.44 m/s and removes particles from 0.53 m/s"
      # (b1 first: its slowest incident judges the shared bed at rest by the strictest limit, so the
      # other batches' variants reuse its bed; liggghts_inputs/studies/fouling.py, Study.bed_run)
      batches:
        b1: {speeds: [0.15, 1.45, 2.1], ensemble: 10}
        b2: {speeds: [0.44, 0.53, 0.96], ensemble: 20}
        b3: {speeds: [0.25, 0.33, 0.91], ensemble: 10}
  # how the lid of a pressed bed moves (fouling.beds.<name>.press): LIGGGHTS's servo wall, at most
  # `speed`, holding the stress for `time` (its approach included), then removed; the bed relaxes,
  # damped, for `relax` before the settling's undamped check
  press: {speed: 0.2, time: 2.0e-4, relax: 5.0e-5, gain: 0.75}
  # the thresholds located (results/tables/fouling_edges.csv; postprocess/fouling_edges.py): each
  # variant's removal onset and bounce window edges, bracketed by its map's speeds and bisected with a
  # full ensemble at each new speed until the bracket lies within `width` of its middle
  edges: {variants: [main], kinds: [removal_onset, bounce_low, bounce_high], width: 0.1}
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
    # --- the mechanism study (fouling.mechanisms): config changes only, gamma as calibrated. The speeds
    # are the main map's 5th and 6th (0.05 x 100^(i/8), rounded to 3 digits as its grid is), so that its
    # ensembles are the reference
    elastic_bed:
      label: "elastic bed (its contacts cannot yield)"
      purpose: "mechanism"
      hypothesis: "the bed's own contacts, loaded past their tiny elastic limit by the impact, dissipate what the incident would need to leave: a bed that cannot yield (the incident still can) gives the energy back, and the incident bounces if the network's rigidity was missing"
      set:
        fouling: {bed_yields: false}
    bonded_elastic_bed:
      label: "bonded elastic network (elastic bed, every contact a neck of X/D 0.24)"
      purpose: "mechanism"
      hypothesis: "an elastic bed whose contacts also hold in tension (necks) is a rigid network: the incident meets the stiffness of the whole bed instead of a few loose spheres, so if rigidity is what the powdery bed lacks, it bounces here most"
      set:
        fouling: {bed_yields: false, sinter: {neck_ratio: 0.24}, speeds: *mechanism_speeds}
    history_spin:
      label: "sticking friction (tangential spring) and spin"
      purpose: "mechanism"
      hypothesis: "the thesis law's kinetic friction (no tangential spring) dissipates every tangential motion and, without spin, the spheres can only slide: a Mindlin-type spring stores and returns tangential work and spin lets contacts roll, so the bed is stiffer in shear and gives more back"
      set:
        fouling: {tangential: history, spin: true, speeds: *mechanism_speeds}
    rolling:
      label: "rolling resistance (epsd2, mu_r 0.1), sticking friction and spin"
      purpose: "mechanism"
      hypothesis: "loose adhesive packings are held by their resistance to sliding and rolling: with sticking friction and spin alone (history_spin) the spheres roll freely out of the incident's way; a rolling torque up to mu_r R* |F_n| (LIGGGHTS's epsd2 beside the law; mu_r = 0.1 assumed, the order fine powders are modelled with) makes the network stiff in rolling too, and the incident bounces if that was what the bed lacked (the limit's load is the study's: the repulsive force, which an adhesive contact at rest keeps)"
      set:
        materials: {bronze: {mu_r: 0.1}}
        fouling: {tangential: history, spin: true, speeds: *mechanism_speeds}
    thornton_ning:
      label: "Thornton & Ning (1998) law (bed and incidents)"
      purpose: "mechanism"
      hypothesis: "the thesis law's adhesion is a constant force that acts until the plastic overlap is recovered; Thornton and Ning's JKR adhesion peaks at pull-off and lets go along the JKR curve: if the law's adhesion holds the incident, the other law lets it bounce"
      set:
        fouling: {law: thornton_ning, friction_load: net, speeds: *mechanism_speeds}
    compacted:
      label: "compacted bed (poured without friction, relaxed over 20 fall times)"
      purpose: "mechanism"
      hypothesis: "a denser bed has more contacts per sphere (coordination) and so a stiffer network: if the powdery bed is too loose to push the incident back, the compacted one bounces it"
      set:
        fouling: {pour: {mu: 0.0, relax_fall_times: 20.0}, speeds: *mechanism_speeds}
    deposited:
      label: "bed grown by deposition (hit and stick, as impaction grows a fouling layer)"
      purpose: "mechanism"
      hypothesis: "a fouling layer grows by impaction, each particle stuck where it lands (Vold's ballistic deposition: solid fraction about 0.15, two contacts a particle), not by a pour that packs it to about half: if the poured bed's structure is what the DEM gets wrong, the deposited bed's outcomes differ from it; since its particles hang on one or two contacts, it is expected to give even less back (no bounce, more removal: a chain breaks off more easily than a packed particle is knocked out)"
      set:
        fouling: {beds: {w12dep: {particles: 1200, width: 12, deposited: true}}, bed: w12dep, speeds: *mechanism_speeds}
    dt_half:
      label: "half the time step"
      purpose: "mechanism"
      hypothesis: "velocity Verlet evaluates friction with the half-step velocity and the thesis law's kinetic friction is regularized per step, which can make adhesive grains stick that should not (LAMMPS's synchronized_verlet answers this): if sticking is an integration artefact, halving the step moves the bounce probability"
      set:
        fouling: {dt_fraction: 0.025, speeds: *mechanism_speeds}
    # --- the bed-history study (fouling.history): the configured bed, pressed after its settling under a
    # flat lid to a consolidation stress sigma_c and released (the settling's law, adhesion included).
    # Where yielding starts: a contact of two 29 um bronze spheres yields at F_el = 5.5 uN of repulsive
    # force (eq 4.20), and adhesion already loads it with F_adh = 1.8 uN at rest (the fresh bed's
    # largest overlap is 0.90 of the elastic limit), so a load of 3.6 uN more yields it. Under a
    # stress sigma a contact carries on average pi d^2 sigma / (phi Z) (phi 0.60, Z 3.0: the fresh
    # bed's), which reaches 3.6 uN at 2.5 kPa; the strongest contacts of a random packing carry about
    # three times the mean, so the first yield near 1 kPa. The grid: 0.3 kPa (below any yield), 1 and
    # 3 kPa (the first contacts, then about the mean one), 10, 30 and 100 kPa (4 to 40 times that).
    # Written before the runs: a contact that has yielded reloads elastically up to its largest past
    # force and holds its adhesion over the larger unloading radius R_c (eq 4.17), so a pressed bed
    # should take less of the incident's energy into new yielding (bounce from a lower threshold, more
    # often) and hold its particles harder (removal later); past some sigma_c the bed is so stiff and
    # its necks so strong that it behaves as the sintered bed (always a bounce, no removal)
    pressed300:
      label: "pressed to 0.3 kPa (below the first yield)"
      purpose: "bed history"
      hypothesis: "below the first contact's yield the press only rearranges the bed a little: the outcomes are the fresh bed's within their intervals (the control of the grid)"
      set:
        fouling: {beds: {p300: {particles: 1200, width: 12, press: {stress: 300.0}}}, bed: p300, speeds: *mechanism_speeds}
    pressed1k:
      label: "pressed to 1 kPa"
      purpose: "bed history"
      hypothesis: "the strongest contacts yield: a few per cent of the contacts, not enough to change what the incident meets at the surface"
      set:
        fouling: {beds: {p1k: {particles: 1200, width: 12, press: {stress: 1000.0}}}, bed: p1k, speeds: *mechanism_speeds}
    pressed3k:
      label: "pressed to 3 kPa"
      purpose: "bed history"
      hypothesis: "about the mean contact yields: if yielded contacts give the incident back, bounce appears here for the 29 and 52 um incidents, and removal drops"
      set:
        fouling: {beds: {p3k: {particles: 1200, width: 12, press: {stress: 3000.0}}}, bed: p3k, speeds: *mechanism_speeds}
    pressed10k:
      label: "pressed to 10 kPa"
      purpose: "bed history"
      hypothesis: "most contacts have yielded, with elastic ranges several times the fresh one's: the bed is elastic to an incident whose contact forces stay below the press's, so bounce is more frequent than at 3 kPa"
      set:
        fouling: {beds: {p10k: {particles: 1200, width: 12, press: {stress: 10000.0}}}, bed: p10k, speeds: *mechanism_speeds}
    pressed30k:
      label: "pressed to 30 kPa"
      purpose: "bed history"
      hypothesis: "as 10 kPa, stronger: the bed's necks (adhesion over R_c) hold most of its particles against the incident, so removal needs higher speeds than on the fresh bed"
      set:
        fouling: {beds: {p30k: {particles: 1200, width: 12, press: {stress: 30000.0}}}, bed: p30k, speeds: *mechanism_speeds}
    pressed100k:
      label: "pressed to 100 kPa"
      purpose: "bed history"
      hypothesis: "the bed is a nearly rigid, strongly bonded network, as the sintered one: the incident bounces at both speeds and removes nothing (the upper end of the grid, past the experiment's powdery bed)"
      set:
        fouling: {beds: {p100k: {particles: 1200, width: 12, press: {stress: 100000.0}}}, bed: p100k, speeds: *mechanism_speeds}
    # past the grid above, added after it ran: up to 100 kPa nothing bounced, and the impact's own
    # elastic Hertz peak force on a bed particle at 0.5-0.889 m/s (0.8-2.6 mN) is about ten times what
    # 100 kPa puts on the mean contact (pi d^2 sigma / (phi Z), 0.1 mN), so the contacts under the
    # incident yielded anew. The press's force matches the impact's at 0.5-2 MPa; it yields the bed
    # more, so the lid holds five times as long
    pressed1M:
      label: "pressed to 1 MPa"
      purpose: "bed history"
      hypothesis: "the mean contact's past force reaches the impact's elastic peak force: the contacts under the incident reload elastically, and the 29 and 52 um incidents bounce at both speeds"
      set:
        fouling: {beds: {p1M: {particles: 1200, width: 12, press: {stress: 1.0e+6}}}, bed: p1M, press: {time: 1.0e-3},
                  speeds: *mechanism_speeds}
    pressed3M:
      label: "pressed to 3 MPa"
      purpose: "bed history"
      hypothesis: "past the impact's forces: if a history of past force is what lets the bed give the incident back, bounce is more frequent still than at 1 MPa"
      set:
        fouling: {beds: {p3M: {particles: 1200, width: 12, press: {stress: 3.0e+6}}}, bed: p3M, press: {time: 1.0e-3},
                  speeds: *mechanism_speeds}
    # the yield stress of micron bronze: Appendix C's 300 MPa is a bulk value; sieved micron powder is
    # harder (atomized particles are quenched and work-hardened, and the yield stress of micron metal
    # volumes rises as their size falls: the indentation size effect, Nix & Gao 1998), and hard-drawn
    # bronze reaches 500-800 MPa, so 2 and 4 times it span the plausible range. On the 1 MPa bed, the
    # least pressed that bounced every batch
    pressed1M_yield2:
      label: "pressed to 1 MPa, yield stress x 2 (600 MPa)"
      purpose: "bed history"
      hypothesis: "a higher yield stress raises the elastic limit (eq 4.20: F_el grows as sigma_y^3): fewer of the incident's contacts yield and the press yields the bed less, so the incident keeps more of its energy and bounces more often than at 300 MPa; removal stays absent, since the necks' adhesion is unchanged"
      set:
        materials: {bronze: {sigma_y: 6.0e+8}, bronze_plate: {sigma_y: 6.0e+8}}
        fouling: {beds: {p1M: {particles: 1200, width: 12, press: {stress: 1.0e+6}}}, bed: p1M, press: {time: 1.0e-3},
                  speeds: *mechanism_speeds}
    pressed1M_yield4:
      label: "pressed to 1 MPa, yield stress x 4 (1.2 GPa)"
      purpose: "bed history"
      hypothesis: "as yield x 2, further: at 1.2 GPa the impacts at 0.5 m/s stay nearly elastic and most incidents bounce"
      set:
        materials: {bronze: {sigma_y: 1.2e+9}, bronze_plate: {sigma_y: 1.2e+9}}
        fouling: {beds: {p1M: {particles: 1200, width: 12, press: {stress: 1.0e+6}}}, bed: p1M, press: {time: 1.0e-3},
                  speeds: *mechanism_speeds}
    # the best of them mapped at every speed of the main map (the kernel's second row)
    pressed1M_yield2_map:
      label: "pressed to 1 MPa, yield stress x 2, every speed of the main map"
      purpose: "bed history"
      hypothesis: "the two speeds of pressed1M_yield2 sit inside every batch's bounce window: below them the incidents stick (the single contact's sticking speeds), above them removal grows until it dominates, as on the fresh bed but later"
      set:
        materials: {bronze: {sigma_y: 6.0e+8}, bronze_plate: {sigma_y: 6.0e+8}}
        fouling: {beds: {p1M: {particles: 1200, width: 12, press: {stress: 1.0e+6}}}, bed: p1M, press: {time: 1.0e-3}}
    # the incidence's spread: the experiment's particles fall down a column from a feeder that knocks
    # them out through a small hole, so their incidence is normal only nominally; a spread of 5 degrees
    # (the angle's mode; its mean 6.3, 95 % of the angles below 12) is assumed as the most that a side
    # view resolving one particle's fall would not have reported as oblique
    pressed1M_tilted:
      label: "pressed to 1 MPa, incidence spread 5 degrees"
      purpose: "bed history"
      hypothesis: "a tilted incident meets the bed's particles off their line of centres, so less of its energy comes back along its path: fewer bounces than straight down, and the rebound (a vertical ratio) lower; a spread this small changes the probabilities within their intervals"
      set:
        fouling: {beds: {p1M: {particles: 1200, width: 12, press: {stress: 1.0e+6}}}, bed: p1M, press: {time: 1.0e-3},
                  incidence: {spread_deg: 5.0}, speeds: *mechanism_speeds}
    # the sintered bed (thesis 3.1.4: it always bounces) under the same changes
    sintered_mech:
      label: "sintered bed (52 um, X/D = 0.24)"
      purpose: "mechanism"
      hypothesis: "the reference of the two below: the sintered variant's bed at the mechanism speeds"
      set:
        fouling: {bed_batch: b2, beds: {s12: {particles: 1200, width: 12}}, bed: s12, pour: {relax_fall_times: 20.0},
                  sinter: {neck_ratio: 0.24}, map_batches: [b2], speeds: *mechanism_speeds}
    sintered_history_spin:
      label: "sintered bed, sticking friction and spin"
      purpose: "mechanism"
      hypothesis: "as history_spin, on the sintered bed: if tangential elasticity is what the sintered bed lacks too, it bounces the incident always, as in the experiment"
      set:
        fouling: {bed_batch: b2, beds: {s12: {particles: 1200, width: 12}}, bed: s12, pour: {relax_fall_times: 20.0},
                  sinter: {neck_ratio: 0.24}, map_batches: [b2], tangential: history, spin: true,
                  speeds: *mechanism_speeds}
    sintered_elastic:
      label: "sintered bed whose contacts cannot yield"
      purpose: "mechanism"
      hypothesis: "as elastic_bed, on the sintered bed: an elastic bonded network of 52 um spheres, the most rigid bed of the study"
      set:
        fouling: {bed_batch: b2, beds: {s12: {particles: 1200, width: 12}}, bed: s12, pour: {relax_fall_times: 20.0},
                  sinter: {neck_ratio: 0.24}, map_batches: [b2], bed_yields: false, speeds: *mechanism_speeds}
