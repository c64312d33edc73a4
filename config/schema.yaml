$schema: "https://json-schema.org/draft/2020-12/schema"
description: Configuration of the bed-impact DEM workflow (config/config.yaml).
type: object
additionalProperties: false
required: [fouling]
$defs:
  law:
    type: string
    enum: [gaebler, hertz, hooke, thornton_ning]
    description: "a contact law of the registry (liggghts_inputs/physics/laws.py): gaebler (the thesis law), stock hertz, hooke, thornton_ning"
  material:
    type: object
    additionalProperties: false
    required: [E, nu, sigma_y, rho, gamma, mu]
    properties:
      E: {type: number, description: "Young's modulus [Pa], > 0"}
      nu: {type: number, description: "Poisson ratio [-], -1 < nu < 0.5"}
      sigma_y: {type: number, description: "yield stress [Pa], > 0; y = 1.59 sigma_y"}
      rho: {type: number, description: "density [kg/m^3], > 0"}
      gamma: {type: number, description: "surface free energy [J/m^2], >= 0; Gamma = 2 sqrt(gamma_i gamma_j)"}
      mu: {type: number, description: "friction coefficient [-], >= 0"}
      mu_r: {type: number, default: 0, description: "rolling friction coefficient [-], >= 0: LIGGGHTS's epsd2 rolling resistance, torque <= mu_r R* |F_n| (0: none, the thesis; needs the thesis law, tangential: history and spin)"}
      d:
        type: [number, "null"]
        description: "particle diameter [m], > 0; null for a wall-only material"
        default: null
  pair:
    type: string
    pattern: "^[A-Za-z][A-Za-z0-9_]*-[A-Za-z][A-Za-z0-9_]*$"
    description: "two material names joined by '-', e.g. steel-nylon"
properties:
  materials:
    type: object
    description: "material name -> properties (thesis Appendix C); names are letters, digits and '_'"
    propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$"}
    additionalProperties: {$ref: "#/$defs/material", description: "one material: its elastic, plastic, adhesive and frictional properties and its diameter"}
    default: {}
  laws:
    type: array
    description: "contact laws of the single-collision figures: gaebler (the thesis law), stock hertz, hooke, thornton_ning"
    items: {$ref: "#/$defs/law"}
    default: [gaebler, hertz]
  stock_restitution:
    description: "restitution given to stock laws: 'calibrated' (the thesis law's at restitution_reference_speed), one number in (0, 1], or a map 'a-b' -> e"
    oneOf:
      - {type: string, enum: [calibrated]}
      - {type: number}
      - {type: object, additionalProperties: {type: number}}
    default: calibrated
  hooke_characteristic_velocity:
    type: number
    exclusiveMinimum: 0
    description: "stock hooke's characteristicVelocity [m/s]: its linear stiffness is k_n = (16/15) sqrt(R*) E* (15 m* V^2 / (16 sqrt(R*) E*))^(1/5), the Hertz stiffness of the pair at this speed, so its contact time matches Hertz's at V only"
    default: 4.5
  restitution_reference_speed:
    type: number
    description: "impact speed [m/s] at which the stock laws are calibrated to the thesis law"
    default: 4.5
  friction_rule:
    type: string
    enum: [min]
    description: "friction coefficient of a pair when friction_pairs does not name it: the lower of the two"
    default: min
  friction_pairs:
    type: object
    description: "per-pair friction coefficient overrides, 'a-b' -> mu"
    additionalProperties: {type: number}
    default: {}
  tangential:
    type: string
    enum: [kinetic_coulomb, history]
    default: kinetic_coulomb
    description: "the thesis law's friction: kinetic_coulomb (eq 4.18, purely kinetic, regularized; the thesis) or history (LIGGGHTS's Coulomb friction with sticking: a tangential spring 8 G* a up to mu |F_n|)"
  spin:
    type: boolean
    description: "integrate particle rotation (false reproduces the thesis, which had none)"
    default: false
  dt_fraction:
    type: number
    description: "time step as a fraction of the Hertz contact time at the impact speed (eq 4.4); at most 0.05"
    default: 0.002
  max_speed:
    type: number
    description: "the highest impact speed [m/s] any run may be asked for (a target path's v<speed>, a speed list): a guard against a mistyped target. The thesis's speeds reach 10 m/s, the fouling study's 5 m/s; the law is quasi-static (thesis 4.1), so far faster impacts are outside it"
    default: 50.0
  collisions:
    type: object
    description: "single collisions behind Figs 4.1, 4.4, 4.5 and the restitution figure"
    additionalProperties: false
    default: {}
    properties:
      contact_time_pairs:
        type: array
        items: {$ref: "#/$defs/pair"}
        description: "pairs of Fig 4.1 (contact time vs speed)"
        default: [steel-nylon, nylon-nylon, steel_100Cr6-steel_100Cr6]
      restitution_pairs:
        type: array
        items: {$ref: "#/$defs/pair"}
        description: "pairs of the restitution-vs-speed figure"
        default: [steel-nylon, nylon-nylon]
      speeds:
        type: array
        items: {type: number}
        description: "impact speeds [m/s] of Fig 4.1"
        default: [0.5, 1, 1.5, 2, 3, 4, 5, 6, 7, 8, 9, 10]
      restitution_speeds:
        type: array
        items: {type: number}
        description: "impact speeds [m/s] of the restitution figure"
        default: [0.1, 0.2, 0.3, 0.5, 0.75, 1, 1.5, 2, 3, 4, 5, 6, 7, 8, 9, 10]
      energy_pair:
        $ref: "#/$defs/pair"
        description: "pair of Figs 4.4 and 4.5"
        default: nylon-nylon
      energy_speeds:
        type: array
        items: {type: number}
        description: "speeds [m/s] of Figs 4.4 and 4.5 (one elastic, one elastic-plastic)"
        default: [1.5, 10]
  beds:
    type: object
    description: "beds of particles (thesis 4.2.2): orthorhombic stacks in a container"
    additionalProperties: false
    default: {}
    properties:
      material: {type: string, description: "bed particle material (a key of materials)", default: nylon}
      wall: {type: string, description: "container material (bottom and side walls)", default: perspex}
      incident: {type: string, description: "incident particle material", default: steel}
      width: {type: integer, description: "particles in an odd layer (even layers: width - 1)", default: 42}
      layers:
        type: array
        items: {type: integer}
        description: "bed heights (layers) to run"
        default: [9, 7, 5]
      laws:
        type: array
        items: {$ref: "#/$defs/law"}
        description: "contact laws of the bed runs"
        default: [gaebler]
      preparation:
        type: string
        enum: [settled, touching, unsettled]
        default: settled
        description: "how a lattice bed is prepared for its impacts: settled under gravity (the pipeline's), the ideal lattice just touching with no gravity at all (no preload; the impact runs without gravity too), or the lattice under gravity with no settling stage"
      bottom:
        type: [string, "null"]
        default: null
        description: "material of the container's bottom (a key of materials without d; null: the wall's)"
      gap:
        type: [number, "null"]
        default: null
        description: "null: side walls only (the bed stays in its plane); a number: the experiment's quasi-2D container, front and back walls this many particle diameters apart (>= 1), particles free to leave the plane"
      imperfect:
        type: object
        additionalProperties: false
        default: {}
        description: "imperfect lattice beds (<bed>-sd<s>-jitter<j>-seed<k>): the diameters' relative standard deviation, in a gap container each centre's distance from the mid-plane (up to jitter d / 2), and the seeds of the ensemble (one bed each); both 0: the ideal lattice"
        properties:
          size_sd: {type: number, default: 0.0, description: "relative standard deviation of the diameters (normal, cut at 2.5 sd), in [0, 0.1]"}
          jitter: {type: number, default: 0.0, description: "gap container only: largest distance of a centre from the mid-plane, in diameters, in [0, 1] (uniform, at most to the walls)"}
          seeds: {type: array, items: {type: integer, minimum: 0}, default: [1], minItems: 1, description: "one bed per seed (the ensemble)"}
      settle:
        type: object
        additionalProperties: false
        description: "settling stage: dt [s], damping_time (m/c of the temporary drag c) [s], t_settle (damped) and t_check (undamped) [s], optionally damped only until at rest (until_rest)"
        default: {}
        properties:
          dt: {type: number, default: 1.0e-6, description: "time step of the settling [s]"}
          damping_time: {type: number, default: 1.5e-4, description: "relaxation time m/c of the drag c of the damped stage [s]"}
          t_settle: {type: number, default: 0.05, description: "damped settling time [s]"}
          t_check: {type: number, default: 0.005, description: "undamped time after the drag is removed [s]"}
          until_rest: {type: number, default: 0, description: "> 0: the damped stage ends at the first check at which the bed's kinetic energy is below this fraction of N m g d (t_settle is then its longest); 0: damped for t_settle"}
          rest_every: {type: number, default: 0.005, description: "interval of those checks [s]"}
      pour:
        type: object
        additionalProperties: false
        description: "beds poured at random (<material>-poured<N>-<W>x<D>...): the pour before the settling, with LIGGGHTS's elastic hertz law and a drag"
        default: {}
        properties:
          fall_times: {type: number, default: 100.0, description: "duration of the pour in fall times sqrt(d/g) of one mean diameter"}
          damping_fall_times: {type: number, default: 0.5, description: "relaxation time m/c of the pour's drag in fall times (terminal speed: that many times sqrt(g d))"}
          insert_fraction: {type: number, default: 0.3, description: "solid fraction of the random insertion (without overlap) above the bottom"}
          classes: {type: integer, default: 7, description: "diameters standing for the normal size distribution (equal number fractions)"}
  impacts:
    type: object
    description: "impacts on the beds (Figs 4.9, 4.10)"
    additionalProperties: false
    default: {}
    properties:
      cases:
        type: array
        items: {type: integer}
        description: "impact cases: 1 centre-on, 2 into the hollow, 3 offset (alpha = 75 deg)"
        default: [1, 2, 3]
      speeds:
        type: array
        items: {type: number}
        description: "impact speeds [m/s]"
        default: [1, 2, 3, 4, 5, 6, 7, 8]
      dt_fraction: {type: number, default: 0.01, description: "time step / incident-bed Hertz contact time at the speed, at most 0.05"}
      t_free: {type: number, default: 2.0e-3, description: "contact-free time after the last contact that ends a run [s]"}
      t_check: {type: number, default: 2.5e-4, description: "interval of the contact check [s]"}
      free_every: {type: integer, minimum: 1, default: 1, description: "the incident's dump interval while it flies up free of contact [steps]; every step while it touches anything or moves down"}
      keep_every: {type: integer, minimum: 1, default: 1, description: "what of the incident's dump is stored: in every stretch of frames in which it touches something, or nothing, the first, the last and every keep_every-th frame (every change of contact state stays exact); 1: every frame"}
      rebound:
        type: object
        additionalProperties: false
        default: {}
        description: "what the velocity ratio is: the incident's rebound after its last separation from the bed (the pipeline's) or its first, its vertical component or its speed, over the impact speed"
        properties:
          separation: {type: string, enum: [last, first], default: last, description: "which separation of the incident from the bed the rebound is taken after: its last or its first"}
          component: {type: string, enum: [vertical, speed], default: vertical, description: "the rebound's vertical velocity component or its speed"}
      points:
        type: object
        description: "poured beds: chosen impact points, case k -> [x, y] as fractions of the container's width and depth (a case not named here: 0 the middle, k >= 1 the k-th random point)"
        default: {}
        additionalProperties:
          type: array
          items: {type: number}
          minItems: 2
          maxItems: 2
  sequences:
    type: object
    description: "picture sequences: name -> {every, until} [s] (frames of the whole bed), contacts (also every contact force)"
    default:
      positions: {every: 8.0e-3, until: 88.0e-3}
      vectors: {every: 5.0e-5, until: 5.0e-4}
      at8ms: {every: 8.0e-3, until: 8.0e-3}
      history: {every: 0, until: 6.0e-4, contacts: true}
      bottom: {every: 2.0e-5, until: 2.0e-3}
      impact3d: {every: 5.0e-4, until: 1.5e-3}
    additionalProperties:
      type: object
      description: "one sequence: its frame interval, its last frame and whether contact forces are dumped"
      additionalProperties: false
      required: [every, until]
      properties:
        every: {type: number, description: "frame interval [s]; 0: every step"}
        until: {type: number, description: "last frame [s]"}
        contacts: {type: boolean, default: false, description: "also dump every particle-particle contact force with each frame"}
  figures:
    type: object
    description: "what the bed figures show"
    default: {}
    properties:
      positions:
        type: object
        description: "Figs 4.7 (case 1) and G.1 (case 3): v [m/s], layers, cases"
        default: {v: 4.5, layers: 9, cases: [1, 3]}
      vectors:
        type: object
        description: "Fig 4.8: v [m/s], layers, case"
        default: {v: 4.5, layers: 9, case: 1}
      regions:
        type: object
        description: "Fig 4.12 and region counts: speeds on 9 layers, one speed on several heights, case, moving threshold"
        default:
          speeds_9_layers: [2.6, 4.5, 7.5]
          layers_at: {v: 5.8, layers: [9, 7, 5]}
          case: 1
          moving_fraction: 0.01
      bed3d:
        type: object
        additionalProperties: false
        description: "results/figures/bed3d.png: a bed cut open through the impact point (law, bed label, incident, case, v [m/s], sequence)"
        default: {law: gaebler, bed: nylon-12x12x6, incident: steel, case: 1, v: 4.5, sequence: impact3d}
        properties:
          law: {$ref: "#/$defs/law", default: gaebler}
          bed: {type: string, default: nylon-12x12x6, description: "bed label: any of liggghts_inputs.beds.LABEL"}
          incident: {type: string, default: steel, description: "incident material (a key of materials)"}
          case: {type: integer, default: 1, description: "lattice: thesis case 1-3; poured: 0 the middle, k >= 1 a random point"}
          v: {type: number, default: 4.5, description: "impact speed [m/s]"}
          sequence: {type: string, default: impact3d, description: "a key of sequences"}
  steel_bed:
    type: object
    description: "the steel bed of thesis 4.2.3 (Fig 4.11): bed label, incident material, speed [m/s], laws"
    additionalProperties: false
    default: {}
    properties:
      bed: {type: string, default: steel_100Cr6-5x1x3-rect, description: "bed label (liggghts_inputs.beds.LABEL), e.g. <material>-<width>x1x<layers>[-rect][-on-<bottom>]"}
      incident: {type: string, default: steel_100Cr6, description: "incident material"}
      v: {type: number, default: 2.7, description: "impact speed [m/s]"}
      laws:
        type: array
        items: {$ref: "#/$defs/law"}
        default: [gaebler, hertz, hooke, thornton_ning]
        description: "contact laws to compare"
  mpi:
    type: object
    description: "MPI ranks of the bed runs, and the launcher Snakemake's resources.mpi names"
    additionalProperties: false
    default: {}
    properties:
      launcher: {type: string, pattern: "^[A-Za-z0-9_./-]+$", default: auto, description: "MPI launcher: auto (srun inside a SLURM job, mpirun elsewhere), mpirun, srun, or a path"}
      ranks: {type: integer, minimum: 1, default: 1, description: "ranks of every bed run unless beds or particles_per_rank say otherwise"}
      beds:
        type: object
        additionalProperties: {type: integer, minimum: 1}
        default: {}
        description: "bed label -> ranks"
      particles_per_rank: {type: integer, minimum: 0, default: 0, description: "> 0: one rank per this many particles, up to max_ranks (0: off)"}
      max_ranks: {type: integer, minimum: 1, default: 2, description: "the most ranks particles_per_rank may give"}
  studies:
    type: object
    description: "studies on the pipeline's settled beds (postprocess/studies.py)"
    additionalProperties: false
    default: {}
    properties:
      friction:
        type: object
        description: "impacts with friction and/or adhesion off (mu = 0, gamma = 0), spin off and on"
        additionalProperties: false
        default: {}
        properties:
          layers: {type: array, items: {type: integer, minimum: 1}, default: [9, 7, 5], description: "bed heights (nylon-<width>x1x<layers>)"}
          case: {type: integer, enum: [1, 2, 3], default: 1, description: "impact case"}
          speeds: {type: array, items: {type: number, exclusiveMinimum: 0}, default: [1.0, 8.0], description: "impact speeds [m/s]"}
  bottom:
    type: object
    description: "the bottom studies of thesis 3.2.3: bare bottom (Fig 3.18d) and compliant bottoms (Fig 3.20)"
    additionalProperties: false
    default: {}
    properties:
      bare:
        type: object
        description: "incident material, wall material, speeds [m/s] of the 0-layer impacts"
        default: {incident: steel, wall: perspex, speeds: [1, 2, 3, 4, 5, 6, 7, 8]}
      compliant:
        type: object
        description: "layers, speed [m/s], case and the bottom materials (names in materials) of the compliant-bottom sweep"
        default: {layers: 9, v: 4.5, case: 1, bottoms: [perspex]}
  comparison:
    type: object
    description: "the contact laws side by side (docs/findings.md)"
    additionalProperties: false
    default: {}
    properties:
      laws:
        type: array
        items: {$ref: "#/$defs/law"}
        default: [gaebler, hertz, hooke, thornton_ning]
        description: "laws compared"
      restitution_pairs:
        type: array
        items: {$ref: "#/$defs/pair"}
        default: [steel-nylon, nylon-nylon, steel-perspex]
        description: "pairs of the restitution comparison ('a-b'; b without a diameter is a wall)"
      restitution_speeds:
        type: array
        items: {type: number}
        default: [0.1, 0.2, 0.3, 0.5, 1, 2, 3, 4.5, 6, 8, 10]
        description: "impact speeds [m/s] of the restitution comparison"
      extra_bed_speeds:
        type: array
        items: {type: number}
        default: [4.5]
        description: "speeds [m/s] added to impacts.speeds for the bed comparison"
      table_speeds:
        type: array
        items: {type: number}
        default: [1, 4.5, 8]
        description: "speeds [m/s] of the comparison table"
      snapshot:
        type: object
        default: {v: 4.5, layers: 9, case: 1}
        description: "the bed 8 ms after impact per law: speed [m/s], layers, case"
  oblique:
    type: object
    description: "oblique single collisions against rigid-body theory (results/oblique/...; spin and tangential as configured)"
    additionalProperties: false
    default: {}
    properties:
      laws: {type: array, items: {$ref: "#/$defs/law"}, default: [gaebler], description: "contact laws"}
      pairs:
        type: object
        additionalProperties: false
        default: {sphere-wall: [steel-perspex], sphere-sphere: [nylon-nylon]}
        description: "kind -> pairs 'a-b' (sphere-wall: b is the wall material)"
        properties:
          sphere-wall: {type: array, items: {$ref: "#/$defs/pair"}, default: [steel-perspex], description: "sphere-on-wall pairs 'a-b' (b: the wall's material)"}
          sphere-sphere: {type: array, items: {$ref: "#/$defs/pair"}, default: [nylon-nylon], description: "sphere-on-sphere pairs 'a-b'"}
      v: {type: number, exclusiveMinimum: 0, default: 2.0, description: "impact speed |v| [m/s]"}
      angles: {type: array, items: {type: number, minimum: 0, exclusiveMaximum: 90}, default: [5, 10, 20, 30, 40, 50, 60, 70, 80], description: "incidence angles from the normal [deg]"}
  ledger:
    type: object
    description: "the gap ledger (liggghts_inputs/studies/ledger.py): hypotheses for the difference between the thesis's DEM, its experiment and this package, each an entry of config changes, run on the nylon beds"
    additionalProperties: false
    default: {}
    properties:
      layers: {type: array, items: {type: integer, minimum: 1}, default: [9, 7, 5], description: "bed heights"}
      cases: {type: array, items: {type: integer, enum: [1, 2, 3]}, default: [1, 2, 3], description: "impact cases"}
      speeds: {type: array, items: {type: number, exclusiveMinimum: 0}, default: [1, 4.5, 8], description: "impact speeds [m/s]"}
      entries:
        type: object
        default: {}
        description: "entry name (letters, digits, '_') -> its ledger item (1-9, the issue's numbering), a label, the hypothesis, and `set`: the config changes (merged into this config: maps key by key, everything else replaced)"
        propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$"}
        additionalProperties:
          type: object
          description: "one ledger entry"
          additionalProperties: false
          required: [item, label, hypothesis, set]
          properties:
            item: {type: integer, minimum: 0, maximum: 9, description: "the ledger item the entry tests (docs/ledger.md), 0: the reference"}
            label: {type: string, description: "the entry's name in tables and figures"}
            hypothesis: {type: string, description: "what the entry is expected to show, written before it runs"}
            set: {type: object, description: "the config changes of the entry (merged into this config)"}
            speeds: {type: [array, "null"], items: {type: number, exclusiveMinimum: 0}, default: null, description: "this entry's speeds [m/s] (null: the ledger's), e.g. all eight for the entries that matter"}
  fouling:
    type: object
    description: "the fouling study (thesis 3.1; liggghts_inputs/studies/fouling.py; config/fouling.yaml): micron bronze incidents of sieved batches on a poured powdery bed, regime maps of stick / bounce / removal"
    additionalProperties: false
    required: [law, tangential, friction_load, spin, material, bottom, batches, bed_batch, beds, bed, pour, settle, speeds, ensemble, dt_fraction, dt_speed, impact, classify, calibration, picture]
    properties:
      law: {$ref: "#/$defs/law", description: "contact law (gaebler: the thesis's)"}
      tangential: {type: string, description: "the thesis law's friction: kinetic_coulomb or history"}
      friction_load: {type: string, description: "load of the Coulomb limit: net (eq 4.18, F_cn + F_adh) or repulsive (F_cn alone)"}
      spin: {type: boolean, description: "integrate rotation"}
      material: {type: string, description: "material of the bed's and the incidents' particles (its d is replaced by the batches')"}
      bed_yields: {type: boolean, default: true, description: "false: a diagnostic bed whose particle-particle and particle-plate contacts cannot yield (yield stress x 1000; the incidents keep the material's)"}
      bottom: {type: string, description: "the plate under the bed (a material with d: null)"}
      batches:
        type: object
        description: "batch name -> mean and standard deviation of the diameter [m] (thesis 3.1.2)"
        propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$"}
        additionalProperties:
          type: object
          description: "one sieved batch: its diameter distribution"
          additionalProperties: false
          required: [mean, sd]
          properties:
            mean: {type: number, description: "mean diameter [m]"}
            sd: {type: number, description: "standard deviation of the diameter [m]"}
      bed_batch: {type: string, description: "the batch the bed is poured from"}
      beds:
        type: object
        description: "bed name -> particles, width (and depth, default the width) of the periodic cell in mean diameters, seed; deposited: grown by hit-and-stick deposition instead of poured"
        propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$"}
        additionalProperties:
          type: object
          description: "one bed: its particles, its periodic cell and its seed"
          additionalProperties: false
          required: [particles, width]
          properties:
            particles: {type: integer, description: "number of bed particles"}
            width: {type: integer, description: "width of the periodic cell [mean diameters of the bed batch]"}
            depth: {type: [integer, "null"], default: null, description: "depth of the periodic cell [mean diameters] (null: the width)"}
            seed: {type: integer, default: 1, description: "seed of the pour's (or the deposition's) random numbers"}
            deposited: {type: boolean, default: false, description: "true: the bed grows by ballistic deposition, each particle stuck where it first touches (liggghts_inputs/beds/deposited.py; the pour's settings are not used)"}
            press:
              type: [object, "null"]
              default: null
              additionalProperties: false
              description: "a bed with a history: after its settling, pressed under a flat lid to a consolidation stress and released (fouling.press says how the lid moves; null: not pressed)"
              required: [stress]
              properties:
                stress: {type: number, description: "the consolidation stress: the lid's force over the periodic cell's area [Pa]"}
      bed: {type: string, description: "the bed of the regime map (a name in beds)"}
      incidence:
        type: object
        additionalProperties: false
        default: {spread_deg: 0.0}
        description: "the incidence of the impacts: straight down, or tilted at random about the vertical"
        properties:
          spread_deg: {type: number, default: 0.0, description: "each member's horizontal velocity components normal with standard deviation v tan(spread_deg), v the map's (vertical) speed, so that its angle from the vertical has a Rayleigh distribution of mode spread_deg [deg] (0: straight down)"}
      press:
        type: object
        additionalProperties: false
        description: "how the lid of a pressed bed (beds.<name>.press) moves: LIGGGHTS's servo wall, with the settling's drag on"
        default: {}
        properties:
          speed: {type: number, default: 0.2, description: "the lid's largest speed [m/s]"}
          time: {type: number, default: 2.0e-4, description: "how long the servo holds the lid at the stress, its approach included [s]"}
          relax: {type: number, default: 5.0e-5, description: "the damped stretch after the lid is removed [s]"}
          gain: {type: number, default: 0.75, description: "the servo's proportional gain: its speed is `speed` times the gain times the force's relative error"}
      pour:
        type: object
        additionalProperties: false
        required: [gravity, fall_times, damping_fall_times, relax_fall_times, relax_gravity, classes, insert_fraction]
        description: "the pour: gravity [m/s^2], its duration and drag in fall times sqrt(d/gravity), the relaxation under 9.81 m/s^2 after it, size classes, insertion solid fraction"
        properties:
          gravity: {type: number, description: "gravity of the pour [m/s^2] (above 9.81: a faster pour)"}
          fall_times: {type: number, description: "duration of the pour [fall times sqrt(d/gravity) of one mean diameter]"}
          damping_fall_times: {type: number, description: "relaxation time m/c of the pour's drag [fall times]"}
          relax_fall_times: {type: number, description: "duration of the relaxation under relax_gravity after the pour [fall times]"}
          relax_gravity: {type: number, description: "gravity of the relaxation [m/s^2]"}
          classes: {type: integer, description: "diameters standing for the batch's normal size distribution (equal number fractions)"}
          insert_fraction: {type: number, description: "solid fraction of the random insertion (without overlap) above the plate"}
          mu: {type: [number, "null"], default: null, description: "the friction coefficient of every contact during the pour (null: the materials'): the bed's porosity follows it"}
      settle:
        type: object
        additionalProperties: false
        required: [damping_time, t_settle, t_check, rest_fraction]
        description: "the settling of the poured bed under the study's law before its impacts"
        properties:
          rest_fraction: {type: number, description: "the bed is at rest below this fraction of the smallest incident kinetic energy of the map"}
          damping_time: {type: number, description: "relaxation time m/c of the settling drag [s]"}
          t_settle: {type: number, description: "damped settling [s]"}
          t_check: {type: number, description: "undamped stretch after it [s]"}
      speeds:
        description: "impact speeds [m/s]: {min, max, n} log-spaced, or a list"
        oneOf:
          - {type: array, items: {type: number}}
          - type: object
            additionalProperties: false
            required: [min, max, n]
            properties: {min: {type: number}, max: {type: number}, n: {type: integer}}
      ensemble: {type: integer, description: "impacts per batch and speed"}
      dt_fraction: {type: number, description: "time step / Hertz contact time of two of the bed's smallest particles at dt_speed"}
      dt_speed: {type: number, description: "the speed the time step is set at [m/s], at least the highest impact speed"}
      impact:
        type: object
        additionalProperties: false
        required: [t_free, t_check, t_max, incident_every]
        description: "how an impact run ends and what it dumps"
        properties:
          t_free: {type: number, description: "contact-free time of the incident that ends a run [s]"}
          t_check: {type: number, description: "interval of the contact check [s]"}
          t_max: {type: number, description: "longest run [s]"}
          incident_every: {type: integer, minimum: 0, description: "interval of the incident's dump [steps]; 0: none"}
          quiet_fraction: {type: number, default: 0.0, description: "a run whose outcome is decided ends (docs: the end of a fouling impact): an atom is at rest below this fraction of the speed sqrt(2 g rise d) that lifts a cluster classify.rise mean bed diameters; 0: off"}
          quiet_time: {type: number, default: 0.0, description: "after the incident's first contact, the run ends once every atom has been at rest, or above the bed (one mean bed diameter over its highest centre) moving up, for this long [s]; 0: off"}
      classify:
        type: object
        additionalProperties: false
        required: [rise]
        description: "how an impact's outcome (stick, bounce, removal) is decided from its last frame"
        properties:
          rise: {type: number, description: "a body out of contact with the bed has left it if its upward speed lifts it this many bed diameters"}
      calibration:
        type: object
        additionalProperties: false
        required: [batch, speed, phenomenon, probability, variants]
        description: "the experiment gamma is calibrated on: the surface energy at which phenomenon's probability for batch at speed is probability"
        properties:
          batch: {type: string, description: "the batch of the observation (a key of batches)"}
          speed: {type: number, description: "the impact speed of the observation [m/s]"}
          phenomenon: {type: string, enum: [stick, bounce, removal], description: "the outcome observed"}
          probability: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "its probability at that speed, in (0, 1)"}
          variants: {type: array, items: {type: string}, description: "the variants that calibrate (each its own gamma)"}
      picture:
        type: object
        additionalProperties: false
        required: [batch]
        description: "the picture of a removal (results/figures/fouling_removal.png)"
        properties:
          batch: {type: string, description: "the batch whose impact at the highest speed is drawn"}
      bounce_picture:
        type: object
        additionalProperties: false
        default: {variant: sintered, batch: b2, frames: 12, window: 3.0e-6}
        description: "the picture of a bounce (results/figures/fouling_bounce.png): the variant's first member of the batch at the speed where most incidents bounced, run again with full-bed frames"
        properties:
          variant: {type: string, default: sintered, description: "the variant drawn (main: the configured study)"}
          batch: {type: string, default: b2, description: "the batch drawn"}
          frames: {type: integer, minimum: 4, default: 12, description: "frames of the picture"}
          window: {type: number, exclusiveMinimum: 0, default: 3.0e-6, description: "how long the picture's run lasts at most [s]"}
      map_batches:
        type: [array, "null"]
        items: {type: string}
        default: null
        description: "the batches of the regime map (null: every batch)"
      ranks: {type: integer, default: 1, description: "MPI ranks of each run"}
      sinter:
        type: object
        additionalProperties: false
        default: {neck_ratio: null, layer: null}
        description: "sintered necks between the bed's particles (thesis 3.1.4; model gaebler's neckRatio)"
        properties:
          neck_ratio: {type: [number, "null"], default: null, description: "X/D of the necks, in (0, 1) (null: a powdery bed)"}
          layer: {type: [number, "null"], default: null, description: "thickness of the sintered top layer in bed mean diameters (null: the whole bed)"}
      sintered_figure:
        type: object
        additionalProperties: false
        default: {variants: []}
        description: "the sintered-bed figure and table (results/figures/fouling_sintered.png): these variants' maps beside thesis 3.1.4's ranges"
        properties:
          variants: {type: array, items: {type: string}, default: [], description: "the variants drawn (names in variants)"}
      kernel:
        type: object
        additionalProperties: false
        default: {}
        description: "the deposition kernel (postprocess/kernel.py; results/tables/fouling_kernel_<variant>.csv, .json, results/figures/fouling_kernel_<variant>.png) and its expectation over flows (results/tables/fouling_flows_<variant>.csv, results/figures/fouling_flows_<variant>.png)"
        properties:
          bootstrap: {type: integer, minimum: 10, default: 200, description: "bootstrap resamples of the members for the intervals of the masses and the fits"}
          draws: {type: integer, minimum: 100, default: 20000, description: "incidents drawn from a flow's distributions"}
          spread: {type: number, exclusiveMinimum: 0, default: 0.3, description: "the flows figure's log-normal speeds: standard deviation over mean"}
          flows:
            type: object
            default: {}
            description: "named flows: speeds and sizes, each {lognormal: {mean, sd}}, {normal: {mean, sd}} or {samples: [...]} [m/s, m]"
            additionalProperties:
              type: object
              additionalProperties: false
              required: [speeds, sizes]
              description: "one flow"
              properties:
                speeds: {type: object, description: "the impact speeds' distribution [m/s]"}
                sizes: {type: object, description: "the incidents' diameters' distribution [m]"}
      history:
        type: object
        additionalProperties: false
        default: {entries: []}
        description: "the bed-history study (results/tables/fouling_history.csv): these variants (main: the configured, fresh bed), each a bed with a history, at `speeds` for every batch"
        properties:
          speeds: {type: array, items: {type: number, exclusiveMinimum: 0}, default: [0.5, 0.889], description: "the table's speeds [m/s]"}
          entries: {type: array, items: {type: string}, default: [], description: "the variants of the study (names in variants; main: the configured study)"}
          best: {type: [string, "null"], default: null, description: "the entry whose deposition kernel the study writes (null: none)"}
          plane:
            type: [object, "null"]
            additionalProperties: false
            default: null
            description: "the calibration plane (results/tables/fouling_plane.csv, results/figures/fouling_plane.png): every surface energy factor times every consolidation stress, each point and batch a generated variant plane_<batch>_g<factor>_s<stress> (null: none)"
            required: [gamma, stress, batches, calibrate, hypothesis]
            properties:
              calibrate: {type: string, description: "the batch the plane calibrates on (the others are its predictions)"}
              gamma: {type: array, items: {type: number}, description: "factors of the configured surface energy of the study's material and bottom"}
              stress: {type: array, items: {type: number}, description: "consolidation stresses of the points' beds [Pa] (the configured bed, pressed)"}
              press: {type: object, default: {}, description: "the points' press (fouling.press keys over fouling.press)"}
              level: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.1, description: "the probability at which an observation is met: an onset where the phenomenon's probability at the experiment's speed reaches it, a bounce window's end where it falls to it"}
              hypothesis: {type: string, description: "what the plane is expected to show, written before it runs"}
              batches:
                type: object
                description: "the batches mapped at each point: their speeds (the experiment's observations of the batch) and ensemble"
                additionalProperties:
                  type: object
                  additionalProperties: false
                  required: [speeds, ensemble]
                  description: "one batch's runs at each point"
                  properties:
                    speeds: {type: array, items: {type: number, exclusiveMinimum: 0}, description: "impact speeds [m/s]"}
                    ensemble: {type: integer, minimum: 1, description: "impacts a speed"}
      mechanisms:
        type: object
        additionalProperties: false
        default: {entries: []}
        description: "the mechanism study of the powdery bed (results/tables/fouling_mechanisms.csv): these variants (main: the configured study) side by side at the speeds each maps"
        properties:
          speeds: {type: [array, "null"], items: {type: number, exclusiveMinimum: 0}, default: null, description: "the table's speeds [m/s] (null: every speed the entries other than main map)"}
          maps: {type: array, items: {type: string}, default: [], description: "entries mapped at the main map's speeds: their regime maps beside the configured study's, and their edges located"}
          entries: {type: array, items: {type: string}, default: [], description: "the variants of the mechanism table (names in variants; main: the configured study)"}
          sintered: {type: array, items: {type: string}, default: [], description: "the sintered variants the table sets beside them"}
          single_contact:
            type: object
            additionalProperties: false
            default: {laws: [gaebler, thornton_ning], batches: null, rel: 0.01, grid_points: 12}
            description: "the single contact (liggghts_inputs/runs/single_contact.py): laws (gaebler, thornton_ning), the batches whose incident hits the plate and a bed particle (null: all), the bisection's relative width and the e(v) grid's points"
            properties:
              laws: {type: array, items: {type: string, enum: [gaebler, thornton_ning]}, default: [gaebler, thornton_ning], description: "the adhesive laws whose single contacts are located"}
              batches: {type: ["array", "null"], items: {type: string}, default: null, description: "the batches whose incident hits the plate and a bed particle (null: all)"}
              rel: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.01, description: "relative width the bisection locates a sticking speed to"}
              grid_points: {type: integer, minimum: 2, default: 12, description: "points of the restitution-vs-speed grid"}
      edges:
        type: object
        additionalProperties: false
        default: {variants: [main], kinds: [removal_onset, bounce_low, bounce_high], width: 0.1}
        description: "the thresholds located by bisection (results/tables/fouling_edges.csv): these variants' (main: the configured study) edges of these kinds, to `width` of the speed"
        properties:
          variants: {type: array, items: {type: string}, default: [main], description: "the variants whose edges are located (main: the configured study)"}
          kinds: {type: array, items: {type: string, enum: [removal_onset, bounce_low, bounce_high]}, default: [removal_onset, bounce_low, bounce_high], description: "the edges: the lowest speed of removal, the lowest and the highest of bounce"}
          width: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.1, description: "relative width of the speed interval an edge is located to"}
      variants:
        type: object
        default: {}
        description: "variant name -> label, hypothesis or purpose, and `set`: changes of the materials and fouling keys"
        propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$"}
        additionalProperties:
          type: object
          description: "one variant of the fouling study"
          additionalProperties: false
          required: [label, set]
          properties:
            label: {type: string, description: "the variant's name in tables and figures"}
            purpose: {type: ["string", "null"], default: null, description: "what the variant is for, when it tests no hypothesis"}
            hypothesis: {type: ["string", "null"], default: null, description: "what the variant is expected to show, written before it runs"}
            set: {type: object, description: "the changes of the materials and fouling keys (merged: maps key by key, everything else replaced)"}
