# Stateless evaluation workers: scale freely, the coordinator picks up new
# pods from DNS and re-sends the batches of pods that go away.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: neuroaction-worker
  labels:
    app.kubernetes.io/name: neuroaction
    app.kubernetes.io/component: worker
spec:
  replicas: 3
  selector:
    matchLabels:
      app.kubernetes.io/name: neuroaction
      app.kubernetes.io/component: worker
  template:
    metadata:
      labels:
        app.kubernetes.io/name: neuroaction
        app.kubernetes.io/component: worker
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
      # SIGTERM makes the worker finish or hand back its in-flight batch.
      terminationGracePeriodSeconds: 30
      containers:
        - name: worker
          image: neuroaction
          command: ["neuroaction-worker"]
          # One evaluation thread per requested CPU. Plaintext inside the
          # cluster network (--insecure); deploy/k8s-tls is this cluster with
          # mutual TLS and a token (and exec probes: Kubernetes' native gRPC
          # probes speak plaintext only).
          args: ["--listen", "0.0.0.0:50051", "--threads", "2", "--insecure"]
          ports:
            - name: grpc
              containerPort: 50051
              protocol: TCP
          resources:
            requests:
              cpu: "2"
              memory: "512Mi"
            limits:
              memory: "1Gi"
          # Both probes ask the standard grpc.health.v1 service the worker
          # serves (Kubernetes >= 1.24 probes gRPC natively).
          readinessProbe:
            grpc:
              port: 50051
            periodSeconds: 5
            failureThreshold: 2
          livenessProbe:
            grpc:
              port: 50051
            initialDelaySeconds: 10
            periodSeconds: 10
            failureThreshold: 3
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
