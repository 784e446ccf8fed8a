<?xml version="1.0" encoding="UTF-8"?>
<!-- test_runtime_security's restricted enclave: it may read topics whose name starts with
     /allowed, and nothing else (no publishing at all); the test's secret topic is not among them. -->
<policy version="0.2.0">
  <enclaves>
    <enclave path="/restricted">
      <profiles>
        <profile ns="/" node="restricted">
          <topics subscribe="ALLOW">
            <topic>/allowed*</topic>
          </topics>
        </profile>
      </profiles>
    </enclave>
  </enclaves>
</policy>
