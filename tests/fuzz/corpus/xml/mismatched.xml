<?xml version="1.0"?>
<world>
<group>
<models><model file="sphere_1_4_4.3d"></models>
</group>
</world>
