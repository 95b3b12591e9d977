# One experiment: the coordinator runs the MOEA's generation loop and sends
# batches to the workers found through the headless Service. After every
# generation it commits a checkpoint to run.sqlite on the volume, so a
# restarted pod (restartPolicy OnFailure) resumes where the last one stopped.
# Run another experiment under another RUN_NAME (and Job name).
apiVersion: batch/v1
kind: Job
metadata:
  name: neuroaction-coordinator
  labels:
    app.kubernetes.io/name: neuroaction
    app.kubernetes.io/component: coordinator
spec:
  backoffLimit: 3
  template:
    metadata:
      labels:
        app.kubernetes.io/name: neuroaction
        app.kubernetes.io/component: coordinator
    spec:
      restartPolicy: OnFailure
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
      containers:
        - name: coordinator
          image: neuroaction
          env:
            - name: RUN_NAME
              value: "nsga2-seed0"
            # How the coordinator's channels are secured: plaintext on the
            # cluster network here; the tls/ overlay sets the TLS flags.
            - name: NEUROACTION_SECURITY
              value: "--insecure"
          command: ["/bin/sh", "-c"]
          args:
            - |
              out="/runs/${RUN_NAME}"
              workers="dns:///neuroaction-worker:50051"
              if [ -f "$out/run.sqlite" ] && [ ! -f "$out/summary.json" ]; then
                exec neuroaction-coordinator --resume "$out" --workers "$workers" --listen 0.0.0.0:50050 $NEUROACTION_SECURITY
              fi
              exec neuroaction-coordinator --config /etc/neuroaction/experiment.json --out "$out" \
                --workers "$workers" --listen 0.0.0.0:50050 $NEUROACTION_SECURITY
          ports:
            - name: grpc
              containerPort: 50050
              protocol: TCP
          resources:
            requests:
              cpu: "500m"
              memory: "512Mi"
            limits:
              memory: "2Gi"
          readinessProbe:
            grpc:
              port: 50050
            periodSeconds: 5
          livenessProbe:
            grpc:
              port: 50050
            initialDelaySeconds: 10
            periodSeconds: 20
            failureThreshold: 3
          securityContext:
            allowPrivilegeEscalation: false
          volumeMounts:
            - name: runs
              mountPath: /runs
            - name: experiment
              mountPath: /etc/neuroaction
              readOnly: true
      volumes:
        - name: runs
          persistentVolumeClaim:
            claimName: neuroaction-runs
        - name: experiment
          configMap:
            name: neuroaction-experiment
