"""Beds of particles: geometry, container, impact positions and the LIGGGHTS includes that build them.

- :mod:`liggghts_inputs.beds.container` -- the container: walls, a gap, periodic boundaries
- :mod:`liggghts_inputs.beds.lattice`   -- lattice beds (orthorhombic, rectangular, close packed), imperfect ones
- :mod:`liggghts_inputs.beds.poured`    -- beds poured at random with a size distribution
- :mod:`liggghts_inputs.beds.deposited` -- beds grown by hit-and-stick deposition
- :mod:`liggghts_inputs.beds.surface`   -- the settled bed's surface: where an incident first touches

This package names the beds (:data:`LABEL`, below) and holds the kinds of bed by name. The ``.in``
files beside the modules are the includes a deck run by hand takes by default (a run writes its own).

The thesis's numerical beds (thesis 4.2, Fig 4.3) stand in a container of
perspex (bottom z = 0, side walls x = 0 and x = W):

- orthorhombic (2D hexagonal, Fig 4.3a): odd layers (1st = bottom, 3rd, ...) of
  ``width`` particles, even layers of ``width - 1`` sitting in the hollows;
- rectangular (Fig 4.3b): every layer of ``width`` particles straight above
  the one below.

All centres of such a planar bed (``depth`` 1) lie in the plane y = 0, and the bed stays
strictly planar: every contact normal and every wall normal lies in that plane and no velocity
has a y component, so every force, in floating point too, has a y component of exactly 0 (the
tests check it).

Beds of any depth: ``width`` x ``depth`` x ``layers`` particles,

- close packed (hexagonal close packed, ABAB...): each layer a triangular lattice of ``depth``
  rows of ``width`` particles (rows d sqrt(3)/2 apart, every other row shifted by d/2), every
  other layer shifted into the hollows of the one below, layers d sqrt(2/3) apart;
- rectangular (simple cubic): every particle straight above, behind and beside its neighbours.

The container (:attr:`Bed.container`): ``walls`` (side walls at the lattice's extent; a planar
bed has none in y), ``periodic`` (periodic in x, and in y for a bed deeper than one particle: an
unbounded layer), or ``gap`` (a planar bed between front and back walls ``gap`` diameters apart,
the quasi-2D container of the experiment, thesis 3.2.1: its particles are free to leave the
plane). The bottom may be of another material than the side walls (a compliant bottom, thesis
Fig 3.20).

Beds poured at random (:class:`PouredBed`): LIGGGHTS's own insertion with a seed and a normal
size distribution (mean and standard deviation), then settled.

Names, as in result paths (:attr:`Bed.label`, :attr:`PouredBed.label`):
``<material>-<width>x<depth>x<layers>[-rect][-sd<s>][-jitter<j>][-seed<k>][-periodic | -gap<g>][-on-<bottom>]``
(an imperfect lattice: diameters and positions scattered, :class:`Bed`) or
``<material>-poured<particles>-<width>x<depth>[-sd<s>][-seed<k>][-periodic | -gap<g>][-on-<bottom>]``
(``-deposited<particles>`` for a bed grown by deposition, :class:`DepositedBed`),
e.g. ``nylon-42x1x9``, ``steel_100Cr6-5x1x3-rect``, ``nylon-12x12x6``, ``nylon-16x16x6-periodic``,
``nylon-42x1x9-gap1.1``, ``nylon-42x1x9-on-bottom_E1e6``, ``nylon-poured200-8x8-sd0.1-seed3``.
"""

from __future__ import annotations

import re

# the three kinds of bed and their container, one module each; imported from here by name
from liggghts_inputs.beds.container import CONTAINERS, Container, Wall  # noqa: F401
from liggghts_inputs.beds.deposited import DepositedBed  # noqa: F401  (a PouredBed grown by hit-and-stick deposition)
from liggghts_inputs.beds.lattice import CASE_ANGLE_DEG, STACKINGS, Bed  # noqa: F401
from liggghts_inputs.beds.poured import MAX_POURED_HEIGHT, PouredBed, normal_classes  # noqa: F401

#: a bed's name (:attr:`Bed.label`, :attr:`PouredBed.label`): material, then a lattice
#: (width x depth x layers, stacking) or a pour (particles, container width x depth in mean
#: diameters, size spread, seed), then the container and the bottom
LABEL = re.compile(
    r"^(?P<material>[A-Za-z][A-Za-z0-9_]*)-"
    r"(?:(?P<width>[0-9]+)x(?P<depth>[0-9]+)x(?P<layers>[0-9]+)(?P<rect>-rect)?"
    r"(?:-sd(?P<lsd>[0-9]+(?:\.[0-9]+)?))?(?:-jitter(?P<jitter>[0-9]+(?:\.[0-9]+)?))?(?:-seed(?P<lseed>[0-9]+))?"
    r"|poured(?P<particles>[0-9]+)-(?P<pwidth>[0-9]+)x(?P<pdepth>[0-9]+)"
    r"(?:-sd(?P<sd>[0-9]+(?:\.[0-9]+)?))?(?:-seed(?P<seed>[0-9]+))?)"
    r"(?P<container>-periodic|-gap(?P<gap>[0-9]+(?:\.[0-9]+)?))?(?:-on-(?P<bottom>[A-Za-z][A-Za-z0-9_]*))?$"
)
#: the same as a Snakemake wildcard constraint (no groups of its own)
LABEL_WILDCARD = re.sub(r"\(\?P<\w+>", "(?:", LABEL.pattern[1:-1])
