echo("\x41\x42", "\x7f", len("\x41"), "\x00", len("\x00"));
echo("\x80", "\xff", len("\x80"));
