"""The ``navigation`` section of a scenario: sensors, their error models, the estimator."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, field_validator, model_validator

from tracker.config import Frozen
from tracker.navigation import imu
from tracker.navigation.gps import GAUSS_MARKOV_TAU_S
from tracker.sim.estimators import ESTIMATORS, SECTIONS, estimator_entry

_FINITE = {"allow_inf_nan": False}


class GpsSpec(Frozen):
    """``navigation.gps``: a fix's error model, its rate and its age (tracker.navigation.gps)."""

    model: Literal["white", "gauss_markov"] = "white"
    rate_hz: float | None = Field(None, gt=0, le=100, **_FINITE)  # default: every control sample
    latency_s: float = Field(0.0, ge=0, le=2.0, **_FINITE)  # a fix older than 2 s is a fault
    # white: each fix's sigma; gauss_markov: the stationary sigma (a km is no longer a GPS)
    sigma_x_m: float = Field(0.0, ge=0, le=1000, **_FINITE)
    sigma_y_m: float = Field(0.0, ge=0, le=1000, **_FINITE)
    tau_s: float = Field(GAUSS_MARKOV_TAU_S, gt=0, le=1e6, **_FINITE)  # gauss_markov only
    bias_x_m: float = Field(0.0, ge=-1000, le=1000, **_FINITE)
    bias_y_m: float = Field(0.0, ge=-1000, le=1000, **_FINITE)
    sigma_v_mps: float = Field(0.1, ge=0, le=10, **_FINITE)  # ground velocity, white, each axis
    sigma_white_m: float = Field(0.0, ge=0, le=1000, **_FINITE)  # gauss_markov: + white noise


class HeadingSensorSpec(Frozen):
    """``navigation.heading``: a magnetometer-like heading sample at every control sample."""

    sigma_rad: float = Field(0.0, ge=0, le=3.15, **_FINITE)  # beyond pi it says nothing
    bias_rad: float = Field(0.0, ge=-3.15, le=3.15, **_FINITE)


class AirspeedSensorSpec(Frozen):
    sigma_mps: float = Field(0.5, ge=0, le=10, **_FINITE)  # white, each sample


class ImuSpec(Frozen):
    """``navigation.imu`` (the ``ekf`` estimator's): densities, bias walks and turn-on bias
    sigmas per axis; defaults the ADIS16448 MEMS IMU (tracker.navigation.imu)."""

    gyro_noise_radps_per_sqrt_hz: float = Field(imu.ADIS16448_GYRO_NOISE, ge=0, le=1, **_FINITE)
    gyro_bias_walk_radps_per_sqrt_s: float = Field(imu.ADIS16448_GYRO_WALK, ge=0, le=1, **_FINITE)
    gyro_turn_on_bias_radps: float = Field(imu.ADIS16448_GYRO_TURN_ON, ge=0, le=1, **_FINITE)
    accel_noise_mps2_per_sqrt_hz: float = Field(imu.ADIS16448_ACCEL_NOISE, ge=0, le=10, **_FINITE)
    accel_bias_walk_mps2_per_sqrt_s: float = Field(imu.ADIS16448_ACCEL_WALK, ge=0, le=10, **_FINITE)
    accel_turn_on_bias_mps2: float = Field(imu.ADIS16448_ACCEL_TURN_ON, ge=0, le=10, **_FINITE)

    def noise(self) -> imu.ImuNoise:
        return imu.ImuNoise(**self.model_dump())


class EkfSpec(Frozen):
    """``navigation.ekf``: what the filter assumes beyond the sensors' own noise."""

    wind_walk_mps_per_sqrt_s: float = Field(0.05, gt=0, le=10, **_FINITE)  # gusts, drift
    wind_prior_mps: float = Field(10.0, gt=0, le=100, **_FINITE)  # the wind at t = 0


class NavigationSpec(Frozen):
    """``navigation``: sensors, their error models and the estimator the law sees through."""

    gps: GpsSpec = GpsSpec()
    heading: HeadingSensorSpec = HeadingSensorSpec()
    airspeed: AirspeedSensorSpec = AirspeedSensorSpec()
    imu: ImuSpec = ImuSpec()
    estimator: str = "none"  # a registered estimator (tracker.sim.estimators)
    ekf: EkfSpec = EkfSpec()

    @field_validator("estimator")
    @classmethod
    def _known(cls, v: str) -> str:
        estimator_entry(v)  # UnknownName (a ValueError) naming the known estimators
        return v

    @model_validator(mode="after")
    def _acts(self) -> NavigationSpec:
        """A key that cannot act is refused (defaults pass)."""
        if self.gps.model == "white":
            for key, default in (("tau_s", GAUSS_MARKOV_TAU_S), ("sigma_white_m", 0.0)):
                if getattr(self.gps, key) != default:
                    raise ValueError(f"gps.{key}: acts only with gps.model gauss_markov")
        entry = estimator_entry(self.estimator)
        for key in SECTIONS:
            section = getattr(self, key)  # the section of that name
            if key not in entry.sections and section != type(section)():
                acting = [n for n in ESTIMATORS if key in ESTIMATORS.get(n).sections]
                raise ValueError(f"{key}: acts only with estimator {' or '.join(acting)}")
        return self
