# The coordinator's channels (to the workers, and its own status and
# registration service on 50050) use the node certificate and the token;
# its probes ask the health service over TLS like the workers'.
- op: replace
  path: /spec/template/spec/containers/0/env/1
  value:
    name: NEUROACTION_SECURITY
    value: "--tls-cert /etc/neuroaction/tls/node.pem --tls-key /etc/neuroaction/tls/node.key --tls-ca /etc/neuroaction/tls/ca.pem --token-file /etc/neuroaction/tls/token"
- op: replace
  path: /spec/template/spec/containers/0/readinessProbe
  value:
    exec:
      command: ["neuroaction-health", "--timeout", "2s",
                "--tls-cert", "/etc/neuroaction/tls/node.pem", "--tls-key", "/etc/neuroaction/tls/node.key",
                "--tls-ca", "/etc/neuroaction/tls/ca.pem", "localhost:50050"]
    timeoutSeconds: 3
    periodSeconds: 5
- op: replace
  path: /spec/template/spec/containers/0/livenessProbe
  value:
    exec:
      command: ["neuroaction-health", "--timeout", "2s",
                "--tls-cert", "/etc/neuroaction/tls/node.pem", "--tls-key", "/etc/neuroaction/tls/node.key",
                "--tls-ca", "/etc/neuroaction/tls/ca.pem", "localhost:50050"]
    timeoutSeconds: 3
    initialDelaySeconds: 10
    periodSeconds: 20
    failureThreshold: 3
- op: add
  path: /spec/template/spec/containers/0/volumeMounts/-
  value:
    name: tls
    mountPath: /etc/neuroaction/tls
    readOnly: true
- op: add
  path: /spec/template/spec/volumes/-
  value:
    name: tls
    secret:
      secretName: neuroaction-tls
      defaultMode: 0440  # readable by fsGroup 10001, the pod's user's group
