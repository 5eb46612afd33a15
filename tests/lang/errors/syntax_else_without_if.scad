cube();
else sphere();
