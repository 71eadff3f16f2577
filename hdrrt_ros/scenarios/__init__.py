"""Scenario files: YAML in ``config/`` → frozen, validated scenario objects."""

from .loader import ConceptualScenario, ScenarioError, find_config, load_conceptual

__all__ = ['ConceptualScenario', 'ScenarioError', 'find_config', 'load_conceptual']
