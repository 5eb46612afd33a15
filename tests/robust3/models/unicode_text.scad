// UTF-8 text with accents and a symbol.
linear_extrude(1) text("Grüße ✓ Ω", size = 6, font = "DejaVu Sans");
