"""Time coordination of several vehicles over a modelled network: pure numerics, no aircraft."""
