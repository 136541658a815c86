# bicopter program (issue 3)
