"""Benchmarks of `run_agent.py bench ...`: same API as `sim.commands` modules."""
