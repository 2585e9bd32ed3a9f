apiVersion: batch/v1
kind: Job
metadata:
  name: reflex-nav-table3
spec:
  completionMode: Indexed
  completions: 50
  parallelism: 10
  backoffLimitPerIndex: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: registry.example.org/reflex-nav:0.1.0   # the binary and the repository's config/
          workingDir: /opt/reflex-nav
          command: ["/bin/sh", "-c"]
          args:
            - >-
              exec reflex-nav experiment table3 --runs 1000 --seed 1
              --settings config/experiments.yaml --threads 2
              --shard "${JOB_COMPLETION_INDEX}/50" --out /results/table3-parts
          resources:
            requests: {cpu: "2", memory: 256Mi}
          volumeMounts:
            - {name: results, mountPath: /results}
      volumes:
        - name: results
          persistentVolumeClaim: {claimName: reflex-nav-results}
