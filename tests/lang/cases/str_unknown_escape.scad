echo("\q", "a\zb", "\a", len("\q"));
