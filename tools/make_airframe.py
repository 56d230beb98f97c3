"""Write the Aerosonde-class JSBSim airframe (aircraft/models/aerosonde/aerosonde.xml) and its
motor and propeller (aircraft/engine/) from the published coefficients, and its rudderless
elevon variant (aircraft/models/aerosonde_elevon/).

The XML is generated so that the nonlinear tables (stall-blended lift, drag polar, CT(J),
CQ(J)) follow their formulas exactly; the generated files are committed. Rerun after a change:
    python tools/make_airframe.py
The published data and the coefficient formulas are in aircraft/book/aerosonde.py.
(Over 300 lines: the templates of one airframe stay together, so the model reads in one file.)
"""

from __future__ import annotations

import math
from pathlib import Path

from aircraft.book.aerosonde import (  # the published data, typed once
    AILERON_MAX_DEG,
    B_M,
    C_M,
    CDDE,
    CELLS,
    CLB,
    CLDA,
    CLDE,
    CLDR,
    CLP,
    CLQ,
    CLR,
    CM0,
    CMA,
    CMDE,
    CMQ,
    CNB,
    CNDA,
    CNDR,
    CNP,
    CNR,
    CQ0,
    CQ1,
    CQ2,
    CT0,
    CT1,
    CT2,
    CYB,
    CYDA,
    CYDR,
    ELEVATOR_MAX_DEG,
    I0_A,
    JX,
    JXZ,
    JY,
    JZ,
    KV_RPM_PER_V,
    MASS_KG,
    PROP_D_IN,
    R_OHM,
    ROTOR_IXX_KGM2,
    RUDDER_MAX_DEG,
    S_M2,
    SERVO_TAU_S,
    V_MAX,
    cd_alpha,
    cl_alpha,
)

ROOT = Path(__file__).resolve().parents[1] / "aircraft"


def alpha_grid() -> list[float]:
    fine = [math.radians(d) for d in range(-30, 31)]
    coarse = [math.radians(d) for d in (-90, -75, -60, -45, -40, -35, 35, 40, 45, 60, 75, 90)]
    return sorted(set(fine + coarse))


def table(fn, grid, var="aero/alpha-rad") -> str:
    rows = "\n".join(f"            {a:10.6f}  {fn(a):10.6f}" for a in grid)
    return (
        f'        <table>\n          <independentVar lookup="row">{var}</independentVar>\n'
        f"          <tableData>\n{rows}\n          </tableData>\n        </table>"
    )


def coeff(name: str, desc: str, factors: list[str], body: str) -> str:
    props = "\n".join(f"          <property>{p}</property>" for p in factors)
    return (
        f'    <function name="aero/coefficient/{name}">\n'
        f"      <description>{desc}</description>\n      <product>\n{props}\n"
        f"{body}\n      </product>\n    </function>"
    )


def value(v: float) -> str:
    return f"          <value>{v:.6g}</value>"


QS = ["aero/qbar-psf", "metrics/Sw-sqft"]
QSB = QS + ["metrics/bw-ft"]
QSC = QS + ["metrics/cbarw-ft"]


def _longitudinal(g: list[float]) -> dict[str, list[str]]:
    """The LIFT, DRAG and PITCH axes (stall-blended tables over the alpha grid ``g``)."""
    lift = [
        coeff(
            "CL_alpha",
            "Lift, stall-blended CL(alpha) (Beard and McLain eq. 4.9)",
            QS,
            table(cl_alpha, g),
        ),
        coeff(
            "CL_q",
            "Lift due to pitch rate",
            QS + ["aero/ci2vel", "velocities/q-aero-rad_sec"],
            value(CLQ),
        ),
        coeff("CL_de", "Lift due to elevator", QS + ["fcs/elevator-pos-rad"], value(CLDE)),
    ]
    drag = [
        coeff(
            "CD_alpha",
            "Drag polar CD0 + CL^2/(pi e AR), flat plate post stall",
            QS,
            table(cd_alpha, g),
        ),
        coeff(
            "CD_de",
            "Drag due to |elevator| (CDde |de|)",
            QS,
            "          <abs><property>fcs/elevator-pos-rad</property></abs>\n" + value(CDDE),
        ),
    ]
    pitch = [
        coeff("Cm_0", "Pitch moment at zero alpha", QSC, value(CM0)),
        coeff("Cm_alpha", "Pitch stiffness", QSC + ["aero/alpha-rad"], value(CMA)),
        coeff(
            "Cm_q", "Pitch damping", QSC + ["aero/ci2vel", "velocities/q-aero-rad_sec"], value(CMQ)
        ),
        coeff("Cm_de", "Pitch due to elevator", QSC + ["fcs/elevator-pos-rad"], value(CMDE)),
    ]
    return {"LIFT": lift, "DRAG": drag, "PITCH": pitch}


def _lateral(rudder: bool = True) -> dict[str, list[str]]:
    """The SIDE, ROLL and YAW axes (without the rudder's terms for a rudderless variant)."""
    side = [
        coeff("CY_beta", "Side force due to sideslip", QS + ["aero/beta-rad"], value(CYB)),
        coeff("CY_da", "Side force due to aileron", QS + ["fcs/aileron-pos-rad"], value(CYDA)),
        coeff("CY_dr", "Side force due to rudder", QS + ["fcs/rudder-pos-rad"], value(CYDR)),
    ][: None if rudder else -1]
    roll = [
        coeff("Cl_beta", "Roll due to sideslip", QSB + ["aero/beta-rad"], value(CLB)),
        coeff(
            "Cl_p", "Roll damping", QSB + ["aero/bi2vel", "velocities/p-aero-rad_sec"], value(CLP)
        ),
        coeff(
            "Cl_r",
            "Roll due to yaw rate",
            QSB + ["aero/bi2vel", "velocities/r-aero-rad_sec"],
            value(CLR),
        ),
        coeff("Cl_da", "Roll due to aileron", QSB + ["fcs/aileron-pos-rad"], value(CLDA)),
        coeff("Cl_dr", "Roll due to rudder", QSB + ["fcs/rudder-pos-rad"], value(CLDR)),
    ][: None if rudder else -1]
    yaw = [
        coeff("Cn_beta", "Weathercock stability", QSB + ["aero/beta-rad"], value(CNB)),
        coeff(
            "Cn_p",
            "Yaw due to roll rate (adverse)",
            QSB + ["aero/bi2vel", "velocities/p-aero-rad_sec"],
            value(CNP),
        ),
        coeff(
            "Cn_r", "Yaw damping", QSB + ["aero/bi2vel", "velocities/r-aero-rad_sec"], value(CNR)
        ),
        coeff("Cn_da", "Adverse yaw due to aileron", QSB + ["fcs/aileron-pos-rad"], value(CNDA)),
        coeff("Cn_dr", "Yaw due to rudder", QSB + ["fcs/rudder-pos-rad"], value(CNDR)),
    ][: None if rudder else -1]
    return {"SIDE": side, "ROLL": roll, "YAW": yaw}


def aero_xml(rudder: bool = True) -> str:
    axes = {**_longitudinal(alpha_grid()), **_lateral(rudder)}

    def axis(name: str, fs: list[str]) -> str:
        return f'  <axis name="{name}">\n' + "\n".join(fs) + "\n  </axis>"

    order = ("LIFT", "DRAG", "SIDE", "ROLL", "PITCH", "YAW")
    return "<aerodynamics>\n" + "\n".join(axis(n, axes[n]) for n in order) + "\n</aerodynamics>"


def surface(name: str, max_deg: float) -> str:
    lim = math.radians(max_deg)
    return f"""    <channel name="{name}">
      <pure_gain name="fcs/{name}-cmd-rad">
        <input>fcs/{name}-cmd-norm</input>
        <gain>{lim:.6f}</gain>
        <clipto><min>{-lim:.6f}</min><max>{lim:.6f}</max></clipto>
      </pure_gain>
      <actuator name="fcs/{name}-actuator">
        <input>fcs/{name}-cmd-rad</input>
        <lag>{1.0 / SERVO_TAU_S:g}</lag>
        <clipto><min>{-lim:.6f}</min><max>{lim:.6f}</max></clipto>
        <output>fcs/{name}-pos-rad</output>
      </actuator>
      <pure_gain name="fcs/{name}-pos-norm-calc">
        <input>fcs/{name}-pos-rad</input>
        <gain>{1.0 / lim:.6f}</gain>
        <output>fcs/{name}-pos-norm</output>
      </pure_gain>
    </channel>"""


ELEVON_MAX_DEG = ELEVATOR_MAX_DEG + AILERON_MAX_DEG  # full elevator and full aileron at once


def elevons() -> str:
    """The elevon variant's FCS: two elevons mixed from the elevator and aileron commands,
    each elevator_cmd x 30 deg +- aileron_cmd x 25 deg; their mean acts as the elevator,
    half their difference as the aileron (so the aerodynamics are the Aerosonde's)."""
    e, a = math.radians(ELEVATOR_MAX_DEG), math.radians(AILERON_MAX_DEG)
    lim = math.radians(ELEVON_MAX_DEG)

    def side(name: str, sign: str) -> str:
        return f"""      <summer name="fcs/elevon-{name}-cmd-rad">
        <input>fcs/elevator-cmd-rad</input>
        <input>{sign}fcs/aileron-cmd-rad</input>
        <clipto><min>{-lim:.6f}</min><max>{lim:.6f}</max></clipto>
      </summer>
      <actuator name="fcs/elevon-{name}-actuator">
        <input>fcs/elevon-{name}-cmd-rad</input>
        <lag>{1.0 / SERVO_TAU_S:g}</lag>
        <clipto><min>{-lim:.6f}</min><max>{lim:.6f}</max></clipto>
        <output>fcs/elevon-{name}-pos-rad</output>
      </actuator>"""

    def mix(name: str, sign: str, lim_rad: float) -> str:
        return f"""      <summer name="fcs/{name}-sum">
        <input>fcs/elevon-left-pos-rad</input>
        <input>{sign}fcs/elevon-right-pos-rad</input>
      </summer>
      <pure_gain name="fcs/{name}-mix">
        <input>fcs/{name}-sum</input>
        <gain>0.5</gain>
        <output>fcs/{name}-pos-rad</output>
      </pure_gain>
      <pure_gain name="fcs/{name}-pos-norm-calc">
        <input>fcs/{name}-pos-rad</input>
        <gain>{1.0 / lim_rad:.6f}</gain>
        <output>fcs/{name}-pos-norm</output>
      </pure_gain>"""

    return f"""    <channel name="elevons">
      <pure_gain name="fcs/elevator-cmd-rad">
        <input>fcs/elevator-cmd-norm</input>
        <gain>{e:.6f}</gain>
        <clipto><min>{-e:.6f}</min><max>{e:.6f}</max></clipto>
      </pure_gain>
      <pure_gain name="fcs/aileron-cmd-rad">
        <input>fcs/aileron-cmd-norm</input>
        <gain>{a:.6f}</gain>
        <clipto><min>{-a:.6f}</min><max>{a:.6f}</max></clipto>
      </pure_gain>
{side("left", "")}
{side("right", "-")}
{mix("elevator", "", e)}
{mix("aileron", "-", a)}
    </channel>"""


def gear(name: str, x_m: float, y_m: float, z_m: float, steer: bool = False) -> str:
    return f"""    <contact type="BOGEY" name="{name}">
      <location unit="M"><x>{x_m}</x><y>{y_m}</y><z>{z_m}</z></location>
      <static_friction>0.8</static_friction>
      <dynamic_friction>0.5</dynamic_friction>
      <rolling_friction>0.05</rolling_friction>
      <spring_coeff unit="N/M">2000</spring_coeff>
      <damping_coeff unit="N/M/SEC">150</damping_coeff>
      <max_steer unit="DEG">{10 if steer else 0}</max_steer>
      <brake_group>NONE</brake_group>
      <retractable>0</retractable>
    </contact>"""


GEAR = "\n".join(
    (
        gear("NOSE", -0.45, 0.0, -0.25, steer=True),
        gear("LEFT_MAIN", 0.08, -0.35, -0.25),
        gear("RIGHT_MAIN", 0.08, 0.35, -0.25),
    )
)
HEADER = """<!--
  Aerosonde-class small fixed-wing UAV for uavtrack-sim. GENERATED by tools/make_airframe.py:
  edit that script, not this file.

  Sources
    R. W. Beard and T. W. McLain, Small Unmanned Aircraft: Theory and Practice, Princeton
    University Press, 2012: ch. 4 (force and moment model, stall blend eqs. 4.9-4.10) and
    app. E (Aerosonde); and the authors' revised Aerosonde parameter set published with their
    simulator (mavsim_python, parameters/aerosonde_parameters.py), which replaced the book's
    notional propulsion model by a real 20-inch propeller and brushless motor.
  Parameter set taken: the revised set (m 11 kg, Jx 0.8244, Jy 1.135, Jz 1.759, Jxz 0.1204
    kg m2, S 0.55 m2, b 2.8956 m, c 0.18994 m, aerodynamic derivatives below).
  Where the sources disagree
    C_n_p: the Python copy has +0.069, the MATLAB copy -0.069. We take -0.069: a rolling wing
      tilts the lift of the down-going half forward, so roll rate produces ADVERSE yaw, and the
      strip-theory estimate C_n_p ~ -C_L/8 ~ -0.065 at the 25 m/s trim agrees in sign and size.
    Cross product of inertia: Beard and McLain define Jxz = +integral(x z dm) (body axes) and
      write the inertia tensor with -Jxz off the diagonal. JSBSim's FGMassBalance reads ixz
      as -integral(x z dm) under its default negated_crossproduct_inertia="true" (the tensor
      then holds +ixz), and as +integral(x z dm) under "false" (the tensor holds -ixz); the
      structural frame (x aft, z up) gives x z the same sign as the body frame. So we say
      negated_crossproduct_inertia="false" and enter ixz = +0.1204: the tensor holds -0.1204,
      as the book's. (An earlier version of the file said "true" with +0.1204: Jxz = -0.1204 in the
      book's convention, which turned the favourable yaw from aileron into adverse yaw.)
    Drag: the book's nonlinear drag, eq. (4.11), C_D = C_D_p + (C_L0 + C_La alpha)^2/(pi e AR)
      with e = 0.9 and the parasitic term C_D_p taken as the set's C_D0 = 0.043 (the set's own
      C_D_p = 0 would leave only induced drag, L/D ~ 80 at 25 m/s), blended to a flat plate
      past stall with the same sigma as lift; C_D_de acts on |elevator|. The set's C_D_alpha
      = 0.03 belongs to the book's linear model and is not used.
  Conventions (Beard and McLain): positive elevator is trailing edge down (nose-down moment,
    Cm_de < 0); positive aileron rolls right; positive rudder yaws left (Cn_dr < 0).
    Commands are normalised to [-1, 1] of the deflection limits.
  Battery: 16 cells (59.2 V) instead of the published 12 (44.4 V), which cannot reach the
    paper's 35 m/s: the no-load motor speed would be below the propeller speed needed.
  Geometry: the aerodynamic reference point, CG and thrust line coincide (the published
    moment coefficients are about the CG).
-->
"""  # the XML's own documentation of its sources and choices


ELEVON_HEADER = """<!--
  The Aerosonde-class UAV of aerosonde.xml WITHOUT A RUDDER, its roll and pitch surfaces
  replaced by two elevons its FCS mixes from the elevator and aileron commands (as a flying
  wing's does): for uavtrack-sim's rudderless path (the yaw loop off). GENERATED by
  tools/make_airframe.py; the sources and choices are aerosonde.xml's. The rudder's terms
  (CY_dr, Cl_dr, Cn_dr) and its channel are gone; the fin stays (C_n_beta, C_n_r).
-->
"""


def fcs_xml(wing: bool) -> str:
    """The flight control channels: elevator, aileron and rudder, or the elevons."""
    if wing:
        return elevons()
    return "\n".join(
        (
            surface("elevator", ELEVATOR_MAX_DEG),
            surface("aileron", AILERON_MAX_DEG),
            surface("rudder", RUDDER_MAX_DEG),
        )
    )


def airframe_xml(variant: str = "aerosonde") -> str:
    wing = variant == "aerosonde_elevon"
    return f"""<?xml version="1.0"?>
{ELEVON_HEADER if wing else HEADER}<fdm_config name="{variant}" version="2.0" release="BETA"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:noNamespaceSchemaLocation="http://jsbsim.sourceforge.net/JSBSim.xsd">
  <fileheader>
    <author>uavtrack-sim</author>
    <filecreationdate>2026-12-14</filecreationdate>
    <version>1.0</version>
    <description>Aerosonde-class UAV (Beard and McLain 2012, revised parameter set)</description>
    <reference refID="BeardMcLain2012" author="R. W. Beard, T. W. McLain"
      title="Small Unmanned Aircraft: Theory and Practice" date="2012"/>
  </fileheader>

  <metrics>
    <wingarea unit="M2">{S_M2}</wingarea>
    <wingspan unit="M">{B_M}</wingspan>
    <chord unit="M">{C_M}</chord>
    <htailarea unit="M2">0.09</htailarea>
    <htailarm unit="M">0.9</htailarm>
    <vtailarea unit="M2">0.05</vtailarea>
    <vtailarm unit="M">0.9</vtailarm>
    <location name="AERORP" unit="M"><x>0</x><y>0</y><z>0</z></location>
    <location name="EYEPOINT" unit="M"><x>-0.3</x><y>0</y><z>0.05</z></location>
    <location name="VRP" unit="M"><x>0</x><y>0</y><z>0</z></location>
  </metrics>

  <mass_balance negated_crossproduct_inertia="false">
    <ixx unit="KG*M2">{JX}</ixx>
    <iyy unit="KG*M2">{JY}</iyy>
    <izz unit="KG*M2">{JZ}</izz>
    <ixz unit="KG*M2">{JXZ}</ixz>
    <emptywt unit="KG">{MASS_KG}</emptywt>
    <location name="CG" unit="M"><x>0</x><y>0</y><z>0</z></location>
  </mass_balance>

  <ground_reactions>
{GEAR}
  </ground_reactions>

  <propulsion>
    <engine file="aerosonde_motor">
      <thruster file="aerosonde_prop">
        <location unit="M"><x>-0.5</x><y>0</y><z>0</z></location>
        <orient unit="DEG"><roll>0</roll><pitch>0</pitch><yaw>0</yaw></orient>
        <sense>1</sense>
      </thruster>
    </engine>
  </propulsion>

  <flight_control name="FCS">
{fcs_xml(wing)}
  </flight_control>

{aero_xml(rudder=not wing)}
</fdm_config>
"""


def motor_xml() -> str:
    return f"""<?xml version="1.0"?>
<!-- Aerosonde brushless DC motor: KV {KV_RPM_PER_V:g} rpm/V, R {R_OHM:g} ohm, i0 {I0_A:g} A
     (Beard and McLain, revised Aerosonde parameters), on {CELLS} cells ({V_MAX:.1f} V) instead
     of the published 12 (44.4 V), which cannot reach 35 m/s: see tools/make_airframe.py.
     GENERATED by tools/make_airframe.py. -->
<brushless_dc_motor name="aerosonde_motor">
  <maxvolts unit="VOLTS">{V_MAX}</maxvolts>
  <velocityconstant>{KV_RPM_PER_V}</velocityconstant>
  <coilresistance unit="OHMS">{R_OHM}</coilresistance>
  <noloadcurrent unit="AMPERES">{I0_A}</noloadcurrent>
</brushless_dc_motor>
"""


def prop_xml() -> str:
    js = [j / 20 for j in range(0, 31)]  # J = 0 .. 1.5
    ct = "\n".join(f"        {j:6.3f}  {CT2 * j * j + CT1 * j + CT0:10.6f}" for j in js)
    # JSBSim's C_POWER: P = Cp rho n^3 D^5, while Q = CQ rho n^2 D^5, so Cp = 2 pi CQ
    cp = "\n".join(
        f"        {j:6.3f}  {2 * math.pi * (CQ2 * j * j + CQ1 * j + CQ0):10.6f}" for j in js
    )
    return f"""<?xml version="1.0"?>
<!-- Aerosonde 20-inch propeller. Thrust and power coefficients follow the published fits
     CT(J) = {CT2} J^2 + ({CT1}) J + {CT0} and CQ(J) = {CQ2} J^2 + {CQ1} J + {CQ0}
     (Beard and McLain, revised Aerosonde parameters), with J = V/(n D), T = CT rho n^2 D^4,
     and C_POWER = 2 pi CQ. Rotor inertia covers propeller and motor bell.
     version="1.1": without it JSBSim's FGPropeller gives the rotor's angular momentum the sign
     opposite to its sense (H = +Ixx omega for sense 1 while the torque reaction is that of a
     rotor turning clockwise seen from behind), so the gyroscopic moment had the wrong sign:
     measured, the yaw acceleration per pitch rate was -Jx/Gamma H instead of +Jx/Gamma H.
     GENERATED by tools/make_airframe.py. -->
<propeller name="aerosonde_prop" version="1.1">
  <ixx unit="KG*M2">{ROTOR_IXX_KGM2}</ixx>
  <diameter unit="IN">{PROP_D_IN}</diameter>
  <numblades>2</numblades>
  <gearratio>1.0</gearratio>
  <table name="C_THRUST" type="internal">
    <tableData>
{ct}
    </tableData>
  </table>
  <table name="C_POWER" type="internal">
    <tableData>
{cp}
    </tableData>
  </table>
</propeller>
"""


def main() -> None:
    (ROOT / "models" / "aerosonde").mkdir(parents=True, exist_ok=True)
    (ROOT / "engine").mkdir(parents=True, exist_ok=True)
    (ROOT / "models" / "aerosonde" / "aerosonde.xml").write_text(airframe_xml())
    (ROOT / "models" / "aerosonde_elevon").mkdir(parents=True, exist_ok=True)
    (ROOT / "models" / "aerosonde_elevon" / "aerosonde_elevon.xml").write_text(
        airframe_xml("aerosonde_elevon")
    )
    (ROOT / "engine" / "aerosonde_motor.xml").write_text(motor_xml())
    (ROOT / "engine" / "aerosonde_prop.xml").write_text(prop_xml())
    print(f"wrote airframe under {ROOT}")


if __name__ == "__main__":
    main()
