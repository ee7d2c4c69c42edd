# Filled in by the firmware work (issue 5).
