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

# Contact laws: the thesis law (`gaebler`, custom_contact/) and stock LIGGGHTS `hertz`.
laws: [gaebler, hertz]

# Coefficient of restitution given to stock laws (they need one). 1.0 is
# undamped Hertz, the reference of eq 4.4.
stock_restitution: 1.0

# Friction coefficient of a pair: `min` takes the lower of the two materials' mu;
# entries in friction_pairs ("a-b": mu) override it for one pair.
friction_rule: min
friction_pairs: {}

# Spin: false reproduces the thesis (no rotation integrated), true is LIGGGHTS's normal behaviour.
spin: false

# Time step as a fraction of the pair's Hertz contact time at the impact speed (eq 4.4).
dt_fraction: 0.002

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
