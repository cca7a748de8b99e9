# SPDX-License-Identifier: GPL-3.0-or-later
# The nginx caching tier (namespace buckle): deploy/nginx/buckle.conf with
# the upstream pointed at the buckled Service, as a ConfigMap; its own
# Deployment (cache on an emptyDir per pod) and Service.  Clients talk to
# the buckle-cache Service.  tests/deploy/manifests.mjs checks that the
# text is deploy/nginx/buckle.conf's from proxy_cache_path on, but for the
# upstream block and the listen line.
apiVersion: v1
kind: ConfigMap
metadata:
  name: buckle-cache
  namespace: buckle
data:
  buckle.conf: |
    proxy_cache_path /var/cache/nginx/buckle levels=1:2 keys_zone=buckle:16m
                     max_size=1g inactive=30d use_temp_path=off;
    # raw target -> normalised key (headers only: a few hundred bytes each)
    proxy_cache_path /var/cache/nginx/buckle-keys levels=1:2 keys_zone=buckle_keys:8m
                     max_size=64m inactive=1d use_temp_path=off;

    # no key from the daemon: not cached, not looked up
    map $buckle_key $buckle_nokey {
        ""      1;
        default 0;
    }

    upstream buckled {
        # the Service spreads connections over the ready pods
        server buckled.buckle.svc.cluster.local:8080 max_fails=1 fail_timeout=2s;
        zone buckled 64k;   # failure state shared by all workers
        keepalive 32;
    }

    server {
        listen 8080;
        server_name _;

        # POST /scene bodies: buckled takes up to --max-body-kb 1024; held in
        # memory so that $request_body is part of the cache key
        client_max_body_size 1m;
        client_body_buffer_size 1m;

        proxy_http_version 1.1;
        proxy_set_header Connection "";
        proxy_set_header Host $host;
        proxy_set_header X-Forwarded-For $proxy_add_x_forwarded_for;
        proxy_connect_timeout 2s;
        proxy_read_timeout 60s;

        proxy_next_upstream error timeout http_502 http_503 http_504 non_idempotent;
        proxy_next_upstream_tries 4;
        proxy_next_upstream_timeout 30s;

        proxy_cache buckle;
        proxy_cache_methods GET HEAD POST;
        proxy_cache_lock on;
        proxy_cache_lock_timeout 60s;
        proxy_cache_lock_age 60s;
        proxy_cache_revalidate on;
        proxy_cache_use_stale updating;
        add_header X-Cache-Status $upstream_cache_status always;

        location / {
            auth_request /.buckle-key;
            auth_request_set $buckle_key $upstream_http_buckle_cache_key;
            proxy_cache_key "$request_method $buckle_key";
            proxy_cache_bypass $buckle_nokey;
            proxy_no_cache $buckle_nokey;
            error_page 500 = @uncached;   # no key: auth_request failed
            proxy_pass http://buckled;
        }
        # POST /scene and /simulate: the JSON body is the request
        location ~ ^/v1/(scene|simulate)$ {
            proxy_cache_key "$request_method $uri $request_body";
            proxy_pass http://buckled;
        }
        location @uncached {
            proxy_cache off;
            proxy_pass http://buckled;
        }
        # the key of the client's target: a subrequest (internal), cached by
        # the raw target; GET without the client's headers or body
        location = /.buckle-key {
            internal;
            proxy_cache buckle_keys;
            proxy_cache_methods GET;
            proxy_cache_key $request_uri;
            proxy_pass_request_headers off;
            proxy_pass_request_body off;
            # (a level's own proxy_set_header replaces all of the server's)
            proxy_set_header Connection "";
            proxy_set_header Host $host;
            proxy_set_header Content-Length "";
            proxy_pass http://buckled/cache-key$request_uri;
        }
        # liveness of the tier itself; the replicas' own /healthz is proxied
        # (never cached: no-store) at /healthz
        location = /nginx-health {
            access_log off;
            default_type application/json;
            return 200 '{"status":"ok"}\n';
        }
    }
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: buckle-cache
  namespace: buckle
  labels: {app.kubernetes.io/name: buckle-cache, app.kubernetes.io/part-of: buckle}
spec:
  replicas: 2
  selector:
    matchLabels: {app.kubernetes.io/name: buckle-cache}
  template:
    metadata:
      labels: {app.kubernetes.io/name: buckle-cache, app.kubernetes.io/part-of: buckle}
    spec:
      terminationGracePeriodSeconds: 60
      automountServiceAccountToken: false
      containers:
        - name: nginx
          image: nginx:1.22
          ports:
            - {name: http, containerPort: 8080, protocol: TCP}
          volumeMounts:
            - {name: conf, mountPath: /etc/nginx/conf.d, readOnly: true}
            - {name: cache, mountPath: /var/cache/nginx}
          resources:
            requests: {cpu: 250m, memory: 64Mi}
            limits: {cpu: "1", memory: 256Mi}
          readinessProbe:
            httpGet: {path: /nginx-health, port: http}
            periodSeconds: 5
          livenessProbe:
            httpGet: {path: /nginx-health, port: http}
            periodSeconds: 10
          lifecycle:
            preStop:
              exec: {command: ["/usr/sbin/nginx", "-s", "quit"]}
      volumes:
        - name: conf
          configMap: {name: buckle-cache}
        - name: cache
          emptyDir: {sizeLimit: 1100Mi}   # results 1g + keys 64m
---
apiVersion: v1
kind: Service
metadata:
  name: buckle-cache
  namespace: buckle
  labels: {app.kubernetes.io/name: buckle-cache, app.kubernetes.io/part-of: buckle}
spec:
  type: ClusterIP
  selector: {app.kubernetes.io/name: buckle-cache}
  ports:
    - {name: http, port: 80, targetPort: http, protocol: TCP}
