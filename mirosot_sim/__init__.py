"""mirosot-sim: a pymunk MiroSot robot-soccer simulator."""
