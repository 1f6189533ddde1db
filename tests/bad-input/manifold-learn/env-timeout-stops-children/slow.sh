# Never answers. The work is done by a child process (as in a pipeline, or
# a driver that starts helpers): 2.5 s after the start it leaves the file
# child-still-running. The learner gives up after 1 s (--env-timeout) and stops
# the environment within 1 s more; the cmd waits 3 s after the learner has
# exited, so the file appears only if the child outlived the stop.
( sleep 2.5; : > child-still-running ) &
wait
