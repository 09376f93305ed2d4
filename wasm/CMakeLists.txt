# Binding layer only (issue 4 fills this in).
