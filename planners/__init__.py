"""Path planners and the wheel-speed controller for two-wheeled soccer robots (numpy only)."""
