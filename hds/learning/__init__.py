"""Learning from demonstration: dynamic movement primitives and time alignment."""
