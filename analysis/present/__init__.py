"""Presentation: tables, figures, formulas and the page's reviewer aids; no physics."""
