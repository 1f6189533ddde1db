# Never answers. The work is done by a child process (as in a pipeline, or a
# driver that starts helpers): it records its pid in child.pid, then runs for
# 10 minutes. Only once the pid is recorded does the header go out, so the
# learner's clock (--env-timeout counts per line) starts again after the child
# exists; the row never comes. The learner gives up 3 s later and must stop
# the environment's whole process group: cmd then waits until that pid is gone.
sh -c 'echo $$ > child.pid.tmp && mv child.pid.tmp child.pid && exec sleep 600' > /dev/null &
until [ -s child.pid ]; do sleep 0.05; done  # (no bound needed: the learner's timeout stops this loop too)
echo o
wait
