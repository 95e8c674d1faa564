base: ../scenarios/E_drive_fault.yaml
vary: {{fault: 1}: 2}
