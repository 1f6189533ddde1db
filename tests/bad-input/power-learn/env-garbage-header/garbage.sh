# Not an environment: a usage message, then it reads on.
echo "usage: robot-driver [-v] PORT"
cat > /dev/null
