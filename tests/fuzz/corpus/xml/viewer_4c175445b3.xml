<world>
<window width="160" height="120" />
<camera><position x="6" y="4" z="8" /><lookAt x="0" y="0" z="0" /></camera>
<group>
<models><model file="sphere_1_16_12.3d" /></models>
<group>
<transform><rotate time="4" x="0" y="1" z="0" /><translate x="2" y="0" z="0" /></transform>
<models><model file="box_1_2.3d" /><model file="sphere_1_8_8.3d" /></models>
</group>
<group>
<transform><translate time="5"><point x="3" y="0" z="0" /><point x="0" y="0" z="3" />
<point x="-3" y="0" z="0" /><point x="0" y="0" z="-3" /></translate></transform>
<models><model file="cone_1_2_8_2.3d" /></models>
</group>
</group>
</world>
