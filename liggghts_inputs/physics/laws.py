"""The contact laws, each named once with what the rest of the package needs to know of it.

A law is a LIGGGHTS contact model the decks include as ``laws/<name>.in`` (this folder), built into
the engine by a line of ``custom_contact/style_contact_model.whitelist``. :data:`LAWS` holds each law's
entry; the config schema's law names, the figures' styles, the deck headers and the whitelist are
checked against it (tests/test_laws_registry.py), and a summary reports of a run only what its law
can say (:meth:`Law.yield_overlap`, :meth:`Law.plastic_overlap_theory`).

To add a law: its deck line in ``laws/<name>.in`` (a header comment that says what it is and which
material properties it reads), its whitelist lines, an entry here, and a test of a run against its
theory (docs/extending.md).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from liggghts_inputs.physics import theory
from liggghts_inputs.physics.materials import Pair

#: the folder of the laws' deck includes (liggghts_inputs/laws/)
INCLUDES = Path(__file__).resolve().parents[1] / "laws"


@dataclass(frozen=True)
class Law:
    """A contact law.

    name          the model's name in LIGGGHTS and in every config and target path
    what          one line: what the law is
    stock         a LIGGGHTS stock law: it takes a coefficient of restitution (for its damping; for
                  thornton_ning its tangential damping only), calibrated or configured
    adhesion      it pulls contacts together (eq 4.17's adhesion, JKR)
    normal_history  values its normal model keeps per contact before the tangential model's
    whitelist     the (tangential, rolling) models it is compiled with (custom_contact/style_contact_model.whitelist)
    style         how its points are drawn (matplotlib keywords) and labelled in the figures
    yield_at      its yield criterion: the overlap [m] past which a contact of a pair yields
                  (None: a law without plasticity)
    offset_after  the permanent overlap [m] a contact of a pair keeps after a largest overlap
                  (given with ``yield_at``)
    """

    name: str
    what: str
    stock: bool
    adhesion: bool
    normal_history: int
    whitelist: tuple[tuple[str, str], ...]
    style: dict = field(default_factory=dict)
    yield_at: Callable[[Pair], float] | None = None
    offset_after: Callable[[Pair, float], float] | None = None

    @property
    def plasticity(self) -> bool:
        """Its contacts yield past a criterion of its own (:meth:`yield_overlap`)."""
        return self.yield_at is not None

    @property
    def include(self) -> Path:
        """The deck include that sets the law's ``contact_model`` (``laws/<name>.in``)."""
        return INCLUDES / f"{self.name}.in"

    @property
    def label(self) -> str:
        return self.style["label"]

    def whitelist_lines(self) -> list[str]:
        """The lines of custom_contact/style_contact_model.whitelist this law needs."""
        return [
            f"GRAN_MODEL({self.name.upper()}, TANGENTIAL_{t}, COHESION_OFF, ROLLING_{r}, SURFACE_DEFAULT)"
            for t, r in self.whitelist
        ]

    def yield_overlap(self, pair: Pair) -> float | None:
        """The overlap [m] past which a contact of ``pair`` yields under this law (None: it cannot)."""
        return None if self.yield_at is None else self.yield_at(pair)

    def plastic_overlap_theory(self, pair: Pair, delta_max: float) -> float | None:
        """The permanent overlap [m] a contact of ``pair`` keeps after a largest overlap ``delta_max``
        (0 while it has not yielded); None for a law without plasticity."""
        return None if self.offset_after is None else self.offset_after(pair, delta_max)


LAWS: dict[str, Law] = {
    law.name: law
    for law in (
        Law(
            "gaebler",
            "the thesis's elastic-plastic-adhesive law (thesis 4.1.1, eqs 4.8-4.19; custom_contact/)",
            stock=False,
            adhesion=True,
            normal_history=4,
            whitelist=(("KINETIC_COULOMB", "OFF"), ("HISTORY", "OFF"), ("HISTORY", "EPSD2")),
            style=dict(color="tab:blue", marker="o", label="thesis law (gaebler)"),
            yield_at=theory.elastic_limit_overlap,  # eq 4.12
            offset_after=lambda pair, delta_max: theory.unloading_state(pair, delta_max)[2],  # delta_p, eq 4.14
        ),
        Law(
            "hertz",
            "LIGGGHTS's stock Hertz spring-dashpot, damping from the coefficient of restitution",
            stock=True,
            adhesion=False,
            normal_history=0,
            whitelist=(("KINETIC_COULOMB", "OFF"), ("HISTORY", "OFF"), ("NO_HISTORY", "OFF")),
            style=dict(color="tab:orange", marker="s", label="stock hertz"),
        ),
        Law(
            "hooke",
            "LIGGGHTS's stock linear spring-dashpot (thesis Appendix B), stiffness from characteristicVelocity",
            stock=True,
            adhesion=False,
            normal_history=0,
            whitelist=(("KINETIC_COULOMB", "OFF"), ("HISTORY", "OFF")),
            style=dict(color="tab:green", marker="^", label="stock hooke"),
        ),
        Law(
            "thornton_ning",
            "LIGGGHTS's Thornton & Ning (1998) elastic-plastic JKR law, its force in closed form (patch 0005)",
            stock=True,
            adhesion=True,
            normal_history=4,
            whitelist=(("HISTORY", "OFF"), ("KINETIC_COULOMB", "OFF")),
            style=dict(color="tab:red", marker="D", label="thornton_ning"),
            yield_at=theory.thornton_ning_yield_overlap,
            offset_after=theory.thornton_ning_unloading_offset,  # the JKR curve it unloads on
        ),
    )
}

#: the laws' names, the thesis law first
NAMES: tuple[str, ...] = tuple(LAWS)
#: the stock laws (they take a coefficient of restitution)
STOCK: tuple[str, ...] = tuple(n for n, law in LAWS.items() if law.stock)


def law(name: str) -> Law:
    """The registry's entry for ``name``; KeyError names the known laws."""
    try:
        return LAWS[name]
    except KeyError:
        raise KeyError(f"unknown contact law {name!r} (known: {', '.join(NAMES)})") from None
