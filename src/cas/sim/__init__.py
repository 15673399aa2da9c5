"""The simulator: what state a program reaches under a domain's PDDL semantics.

It sits below the pipeline, the datasets, the evaluation and the editor because all of them need it:
the evaluation scores final states, the datasets' critical-action reduction asks which steps a planner
would imply, and the editor checks each block as it is edited.

    from cas.sim import simulate, check_program
"""

from cas.sim.state import SimulationResult, Simulator, StepCheck, check_program, simulate, simulator_for

__all__ = ["SimulationResult", "Simulator", "StepCheck", "check_program", "simulate", "simulator_for"]
