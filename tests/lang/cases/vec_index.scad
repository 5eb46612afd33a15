v = [10, 20, 30];
echo(v[0], v[2], v[3], v[-1], v[1.9], v[-0.5], v[undef], v["1"], v[true]);
echo(v.x, v.y, v.z, [1, 2].z);
echo(v[0/0], v[1/0]);
