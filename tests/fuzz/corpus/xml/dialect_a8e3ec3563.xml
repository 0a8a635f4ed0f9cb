<world>
    <group>
        <transform>
            <trnaslate x="1" y="0" z="0" />
            <rotate angle="30" x="0" y="1" z="0" />
        </transform>
        <models>
            <model file="a.3d">
                <colour><diffuse R="1" G="2" B="3" /></colour>
            </model>
            <model primitive="sphere" radus="1" slices="8" stacks="6" />
        </models>
    </group>
    <lights><light type="point" posX="1" posY="2" pozZ="3" /></lights>
</world>