# Six walls. Stress targets: variables sx, sy, sz (Pa) are names of equal-style
# variables or "fixed" handled by the deck. Areas from the opposite walls' positions.
variable Ax equal (f_wyhi[1]-f_wylo[1])*(f_wzhi[1]-f_wzlo[1])
variable Ay equal (f_wxhi[1]-f_wxlo[1])*(f_wzhi[1]-f_wzlo[1])
variable Az equal (f_wxhi[1]-f_wxlo[1])*(f_wyhi[1]-f_wylo[1])
variable Vbox equal (f_wxhi[1]-f_wxlo[1])*(f_wyhi[1]-f_wylo[1])*(f_wzhi[1]-f_wzlo[1])
