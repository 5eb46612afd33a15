echo(version(), version_num(), version()[0] >= 2021);
echo(str(version()), len(version()));
