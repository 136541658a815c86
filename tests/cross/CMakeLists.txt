# filled in by the Cortex-M4F check
