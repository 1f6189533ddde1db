# sh expected.sh > expout: a flat outcome, m = 0.3, against the target 0.6.
printf 'status 0\nlearned_error,0.3\nreached,0\nquery,0.5\nno query rolled out twice\n'
