"""Early stops: a phase ends once the mean grain kinetic energy is below ke_rest.

The pour may stop after a minimum of 0.15 s, the final settling after 0.05 s (so a
column that is momentarily still at the start of its collapse is not taken as at rest).
"""

from __future__ import annotations

from . import HEALTH_EVERY, Block, Span


def pour_stop(ke_rest: float) -> Block:
    return Block("pour_stop", setup=(
        f"variable poured equal (time>0.15)*(v_kepg<{ke_rest:.6g})",))


def fate_stop(after: tuple[str, ...], d: float, height: float, kept: float, lifted: bool
              ) -> Block:
    """The column stops once its fate is decided: the mold's rim above its top (none when
    the mold was removed at once), the top below ``height`` H_i and fewer than ``kept`` of
    its grains on the footprint (H_i and the grains taken as the lift starts). Neither can
    come back (nothing lifts grains), so it stays collapsed by height at any gamma >=
    ``height`` and by escape at any keep >= ``kept``. Checked every HEALTH_EVERY steps
    during the phases ``after`` (the lift's, then settle), each of which it ends; after a
    lift phase it jumps to the final dump. The log says ``FATE decided``."""
    first = after[0]
    rim = f"(v_mdz>v_Htop+{d:.9g})*" if lifted else ""
    jump = 'if "${fate} > 0.5" then "print \'FATE decided\'" "jump SELF fatedone"'
    acts = [(f"before:{first}", "variable H0 equal $(v_Htop)"),
            (f"before:{first}", "variable N0 equal $(v_nfp)"),
            (f"before:{first}", f"variable fate equal {rim}(v_Htop<{height:.6g}*v_H0)*"
                                f"(v_nfp<{kept:.6g}*v_N0)")]
    acts += [(f"after:{ph}", jump) for ph in after[:-1]]
    acts += [(f"after:{after[-1]}", 'if "${fate} > 0.5" then "print \'FATE decided\'"'),
             (f"after:{after[-1]}", "label fatedone")]
    return Block("fate_stop", spans=(Span(("fate",), (
        f"fix fate all halt {HEALTH_EVERY} v_fate > 0.5 error continue",),
        frozenset(after)),), actions=tuple(acts))


def settle_stop(ke_rest: float) -> Block:
    return Block("settle_stop", setup=(
        "variable t1 equal 0.0",
        f"variable rested equal (time-v_t1>0.05)*(v_kepg<{ke_rest:.6g})"),
        actions=(("before:settle", "variable t1 equal $(time)"),))
