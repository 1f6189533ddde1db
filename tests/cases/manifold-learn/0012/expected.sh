# sh expected.sh > expout: the closed form of 0001 (eq. (14), alpha = 1,
# o(s) = s/2 + 1/4), with one trajectory made (the last line: 1, not 4).
echo "status 0"
sh "$(dirname "$0")/../0001/expected.sh" | sed '$s/^4$/1/'
