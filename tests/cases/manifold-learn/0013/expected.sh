# sh expected.sh > expout: eq. (14), alpha = 1, o(s) = s/2 + 1/4: the 2nd
# roll-out, s = 11/16, has the error 1/32.
printf 'status 0\nthe same output\nthe log unchanged\nstatus 0\n'
printf 'learned_error,0.03125\nreached,1\nrollouts,2\nupdates,1\nquery,0.6875\n4\n4\n'
