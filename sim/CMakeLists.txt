# simulator library (issue 3)
