"""Numerical methods with no helicopter in them: Newton's method, perturbation Jacobians, modes, controllability and observability, matrix studies."""
