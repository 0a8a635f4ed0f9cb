<model type="4" size="3">
    <point x="0" y="0" z="0"/>
    <point x="0" y="0" z="1"/>
    <point x="1" y="0" z="0"/>
    <normals>
        <point x="0" y="1" z="0"/>
        <point x="0" y="1" z="0"/>
        <point x="0" y="1" z="0"/>
    </normals>
    <texture>
        <point x="0" y="0"/>
        <point x="0" y="1"/>
        <point x="1" y="0"/>
    </texture>
</model>
