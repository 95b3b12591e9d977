# The worker serves TLS on 50051 and requires a client certificate from the
# cluster's CA (mutual TLS) and the token; its probes ask the health service
# over the same TLS, presenting the node certificate.
- op: replace
  path: /spec/template/spec/containers/0/args
  value: ["--listen", "0.0.0.0:50051", "--threads", "2",
          "--tls-cert", "/etc/neuroaction/tls/node.pem", "--tls-key", "/etc/neuroaction/tls/node.key",
          "--tls-ca", "/etc/neuroaction/tls/ca.pem", "--token-file", "/etc/neuroaction/tls/token"]
- op: replace
  path: /spec/template/spec/containers/0/readinessProbe
  value:
    exec:
      command: ["neuroaction-health", "--timeout", "2s",
                "--tls-cert", "/etc/neuroaction/tls/node.pem", "--tls-key", "/etc/neuroaction/tls/node.key",
                "--tls-ca", "/etc/neuroaction/tls/ca.pem", "localhost:50051"]
    timeoutSeconds: 3
    periodSeconds: 5
    failureThreshold: 2
- op: replace
  path: /spec/template/spec/containers/0/livenessProbe
  value:
    exec:
      command: ["neuroaction-health", "--timeout", "2s",
                "--tls-cert", "/etc/neuroaction/tls/node.pem", "--tls-key", "/etc/neuroaction/tls/node.key",
                "--tls-ca", "/etc/neuroaction/tls/ca.pem", "localhost:50051"]
    timeoutSeconds: 3
    initialDelaySeconds: 10
    periodSeconds: 10
    failureThreshold: 3
- op: add
  path: /spec/template/spec/containers/0/volumeMounts
  value:
    - name: tls
      mountPath: /etc/neuroaction/tls
      readOnly: true
# The Secret's files are root's; the group the pod's user runs in may read them.
- op: add
  path: /spec/template/spec/securityContext/fsGroup
  value: 10001
- op: add
  path: /spec/template/spec/volumes
  value:
    - name: tls
      secret:
        secretName: neuroaction-tls
        defaultMode: 0440
