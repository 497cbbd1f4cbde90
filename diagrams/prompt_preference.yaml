# The default prompt's preference: unseen-test preference no. 0 (never trained on).
- name: demo-top-Tpgc-BstbP
  first_rack: top
  top:
  - small_plate
  - glass
  - cup
  bottom:
  - small_bowl
  - tray
  - big_bowl
  - big_plate
