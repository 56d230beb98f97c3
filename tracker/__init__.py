"""The paper's tracking design (C. B. Low, IEEE CCA 2010): error model, law, gain and rate
design, trajectory generator, the closed loop, and the product's CLI, logging and batches.

The pure-numerics modules (angles, messages, error, law, design, generator, kinematic) do not
import JSBSim.
"""
