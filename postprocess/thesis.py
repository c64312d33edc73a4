"""Numbers the thesis reports, to draw beside the project's (thesis 3.2, 4.2).

Point values are the thesis's DEM velocity ratios as its text quotes them (4.2.2);
bands are the experimental ranges of Figs 3.17 and 3.18.
"""

#: DEM velocity ratio quoted in the text: (layers, case) -> {speed [m/s]: ratio}
DEM_VELOCITY_RATIO = {
    (9, 1): {1.0: 0.46},
    (7, 1): {1.0: 0.60, 8.0: 0.57},
    (5, 1): {1.0: 0.72, 8.0: 0.63},  # "72 percent" at 1 m/s; "from 71 to 63 percent" over 1-8 m/s
    (7, 3): {1.0: 0.50, 8.0: 0.50},  # "round 50 percent"
    (5, 3): {1.0: 0.60, 8.0: 0.55},
}

#: DEM case differences quoted for 9 layers: case 1 minus case n, in ratio units (ranges)
DEM_CASE_DIFFERENCE_9 = {2: (0.01, 0.02), 3: (0.08, 0.08)}

#: experimental velocity-ratio bands (Figs 3.17, 3.18): layers -> (low, high)
EXPERIMENT_BAND = {9: (0.22, 0.30), 7: (0.26, 0.35), 5: (0.32, 0.38), 0: (0.80, 0.80)}

#: experimental 9-layer values per case (Fig 3.17)
EXPERIMENT_CASE_9 = {1: 0.25, 2: 0.30}

#: steel bed (4.2.3): DEM event times after first contact [ms], each defined per contact episode
#: as the thesis's text describes it (postprocess.steel_bed.EVENT_DEFINITIONS)
STEEL_BED_EVENTS_MS = {
    "incident velocity zero": 0.06,
    "target velocity zero": 0.09,
    "particle 2 moving up": 0.32,
    "target hits the incident again": 0.35,
    "incident back at its start": 0.42,
}
#: the thesis's words for each event (4.2.3)
STEEL_BED_EVENT_TEXT = {
    "incident velocity zero": "after 0.06 ms the speed of the incident particle becomes zero and the contact "
    "with the target particle is broken",
    "target velocity zero": "after 0.09 ms the velocity of the target particle becomes zero and the contact "
    "with bed particle 2 is lost",
    "particle 2 moving up": "after 0.32 ms bed particle 2 starts to move upward",
    "target hits the incident again": "after 0.35 ms the target collides with the incident particle",
    "incident back at its start": "after 0.42 ms the incident particle reaches its original position",
}
#: steel bed: observable -> (thesis DEM, experiment of 3.2.4)
STEEL_BED = {
    "incident contact time [ms]": (0.403, 0.404),
    "rebound velocity [m/s]": (None, 1.52),
    "first force maximum, target-incident [ms]": (0.0255, None),
    "first force maximum, target-particle 2 [ms]": (0.056, None),
    "force propagation speed [m/s]": (655.0, None),
}
