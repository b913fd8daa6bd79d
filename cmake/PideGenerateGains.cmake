# placeholder: pide_generate_gains() is defined by the gains_gen work
