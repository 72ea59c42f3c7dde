"""The referee: the MiroSot laws a simulation can judge, as events and restarts.

``ref = Referee(world); ref.start()``, then ``events = ref.update()`` after every
``world.step(1)``.
"""

from mirosot_sim.referee.events import KINDS, Event
from mirosot_sim.referee.placement import PlacementError, Placer
from mirosot_sim.referee.referee import Referee
from mirosot_sim.state import PHASES, GameState

__all__ = ["KINDS", "PHASES", "Event", "GameState", "PlacementError", "Placer", "Referee"]
