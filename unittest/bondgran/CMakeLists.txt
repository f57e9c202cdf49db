# pair_style bond/gran tests (issue 3). Two-particle closed forms first.
set(PAIR_FILES case_axial.in case_shear.in case_bend.in case_twist.in case_tbreak.in
               case_sbreak.in case_osc.in)
foreach(c axial shear bend twist tbreak)
  poresp_deck_test(NAME bondgran_pair_${c} DECK pair.in NP 1 CHECK check_pair.py
                   VARS case=${c} FILES ${PAIR_FILES} CHECK_ARGS ${c} TIMEOUT 120)
endforeach()
poresp_deck_test(NAME bondgran_pair_sbreak DECK pair.in NP 1 CHECK check_pair.py
                 VARS case=sbreak FILES ${PAIR_FILES} CHECK_ARGS sbreak TIMEOUT 120)
poresp_deck_test(NAME bondgran_pair_sbreak_preload DECK pair.in NP 1 CHECK check_pair.py
                 VARS case=sbreak preload=5e-7 FILES ${PAIR_FILES} CHECK_ARGS sbreak 5e-7 TIMEOUT 120)
# undamped pair: 10^4 periods of 500 steps (about 10 s)
poresp_deck_test(NAME bondgran_pair_osc DECK pair.in NP 1 CHECK check_pair.py
                 VARS case=osc periods=10000 FILES ${PAIR_FILES} CHECK_ARGS osc 10000 TIMEOUT 300)
# a bond straddling the boundary of two ranks (processors 2 1 1 splits at x = 1 mm,
# between the two atoms) must break on the same closed-form step as in serial
poresp_deck_test(NAME bondgran_pair_tbreak_np2 DECK pair.in NP 2 CHECK check_pair.py
                 VARS case=tbreak FILES ${PAIR_FILES} CHECK_ARGS tbreak TIMEOUT 120)
poresp_deck_test(NAME bondgran_pair_sbreak_np2 DECK pair.in NP 2 CHECK check_pair.py
                 VARS case=sbreak preload=5e-7 FILES ${PAIR_FILES} CHECK_ARGS sbreak 5e-7 TIMEOUT 120)
poresp_deck_test(NAME bondgran_pair_bend_np2 DECK pair.in NP 2 CHECK check_pair.py
                 VARS case=bend FILES ${PAIR_FILES} CHECK_ARGS bend TIMEOUT 120)
