# filled in by the fuzzylite cross-check
