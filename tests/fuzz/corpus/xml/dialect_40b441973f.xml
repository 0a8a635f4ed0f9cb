<world>
    <window width="-5" height="600" />
    <lights><light type="laser" /></lights>
    <group>
        <transform><rotate angle="abc" x="0" y="1" z="0" /></transform>
        <models>
            <model file="a.3d"><color><ambient R="300" G="0" B="0" /></color></model>
        </models>
    </group>
</world>