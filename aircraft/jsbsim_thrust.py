"""A loss of thrust on a JSBSim aircraft (part of the JSBSim adapter): JSBSim's propellers
have no run-time thrust factor, so in a flight with a thrust_fraction event every thruster
carries an external force along the body x axis at its location (added to the model while it
loads: ``jsbsim_load.thrust_loss_forces``; magnitude 0 until used). With a
``thrust_fraction`` f the force is set, at every autopilot step, to -(1 - f) times the
thruster's thrust of the last tick: the net thrust is f T along the thrust line (exact for a
thrust line along body x; the force lags the thrust by one step)."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from copy import deepcopy

from tracker.units import LBF_N

THRUST_LOSS_FORCE = "uavtrack_thrust_loss_{i}"  # external_reactions/<name>/magnitude, lbf


def add_thrust_loss_forces(top: ET.Element) -> int:
    """Give each thruster of the aircraft file's tree an external force at its location along
    the body x axis, of magnitude 0 (no effect) until a fault sets it to cancel part of that
    thruster's thrust (``aircraft/jsbsim_thrust.py``); the number of forces added."""
    thrusters = [t for t in top.iterfind("propulsion/engine/thruster")]
    if not thrusters:
        return 0
    ext = top.find("external_reactions")
    if ext is None:
        ext = ET.SubElement(top, "external_reactions")
    for i, t in enumerate(thrusters):
        force = ET.SubElement(ext, "force", name=THRUST_LOSS_FORCE.format(i=i), frame="BODY")
        loc = t.find("location")
        if loc is not None:
            force.append(deepcopy(loc))
        else:
            ET.SubElement(force, "location", unit="IN").extend(
                [_el("x", "0"), _el("y", "0"), _el("z", "0")]
            )
        d = ET.SubElement(force, "direction")
        d.extend([_el("x", "1"), _el("y", "0"), _el("z", "0")])
    return len(thrusters)


def _el(tag: str, text: str) -> ET.Element:
    e = ET.Element(tag)
    e.text = text
    return e


class ThrustLoss:
    """The thrust-cancelling forces of one plant (one per thruster)."""

    def __init__(self, plant) -> None:
        pm = plant.fdm.get_property_manager()
        names = [
            f"external_reactions/{THRUST_LOSS_FORCE.format(i=i)}/magnitude"
            for i in range(plant.n_engines)
        ]
        if not plant.n_engines or not all(pm.hasNode(n) for n in names):
            from aircraft.jsbsim_load import JSBSimError

            raise JSBSimError(f"{plant.aircraft}: no thruster to take a thrust_fraction")
        self._force = [pm.get_node(n) for n in names]
        self._thrust = plant.engines.nodes["thrust"]
        self.lost = 0.0  # 1 - f
        self._plant = plant

    @classmethod
    def of(cls, plant) -> ThrustLoss:
        """The plant's (made on first use)."""
        if plant.thrust_loss is None:
            plant.thrust_loss = cls(plant)
        return plant.thrust_loss

    def set_fraction(self, fraction: float) -> None:
        self.lost = 1.0 - fraction
        self.update()

    def update(self) -> None:
        """The forces for the thrust now (called at each command while a loss acts)."""
        lost = self.lost
        for force, thrust in zip(self._force, self._thrust, strict=False):
            force.set_double_value(-lost * thrust.get_double_value())

    def thrust_n(self) -> float:
        """The net thrust of every thruster now, N (the propellers' minus the loss)."""
        t = sum(n.get_double_value() for n in self._thrust)
        f = sum(n.get_double_value() for n in self._force)
        return (t + f) * LBF_N
