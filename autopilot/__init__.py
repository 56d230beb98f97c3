"""Python-side PID autopilots (airspeed, heading, altitude) and their bandwidth identification."""
