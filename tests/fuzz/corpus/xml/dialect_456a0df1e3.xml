<world>
    <group>
        <models>
            <model primitive="sphere" radus="1" slices="8" stacks="6" />
            <model primitive="torus" radius="1" tub="0.2" slices="8" stacks="6" />
        </models>
    </group>
</world>