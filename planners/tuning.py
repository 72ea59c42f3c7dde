"""Constants of the planning algorithms, shared by the numpy references and the compiled
kernels (a leaf module: it imports nothing of the package)."""

# Bézier repair (planners.bezier_planner): a point pushes its obstacle's closest sample
# this many times what the curve lacks there (neighbouring samples move less, so an exact
# first-order step usually falls short) ...
OVERSHOOT = 1.6
# ... unless its basis weight there is below this (it would have to move too far) ...
MIN_PUSH_WEIGHT = 0.05
# ... by at most this many clearances per pass (the next pass re-linearises).
STEP_LIMIT = 2.0
# An obstacle closer than this (m) to the curve is pushed across it along the normal.
SIDEWAYS_BELOW = 1e-3
