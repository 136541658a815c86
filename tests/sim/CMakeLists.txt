# simulator tests (issue 3)
