# Writes the header at once, and the row only after 30 s.
echo o
exec sleep 30
