"""The renderer's palette (RGB)."""

from __future__ import annotations

TEAM = {"blue": (40, 110, 255), "yellow": (250, 205, 20)}
PATH = {"blue": (120, 170, 255), "yellow": (255, 228, 120)}
BALL = (255, 128, 0)
PITCH = (22, 26, 30)  # a MiroSot pitch is black
GOAL = (44, 48, 56)
LINES = (210, 210, 210)
WALL = (128, 128, 136)
SURROUND = (64, 66, 72)
OUTLINE = (10, 10, 12)
FRONT = (245, 245, 245)  # the front face of a robot: its heading
HUD = (14, 14, 18)
TEXT = (236, 236, 236)
DIM = (150, 150, 156)
BANNER = (0, 0, 0, 170)
TRACK = (70, 70, 78)
